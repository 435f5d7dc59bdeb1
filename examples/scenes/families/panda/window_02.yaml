# window problem 2 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.628195, 0.282552, 0.608188], "rpy": [0.0, 0.0, -5.140801], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.562784, -0.444511, 0.608188], "rpy": [0.0, 0.0, -5.140801], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.26, 0.42], "pose": {"position": [0.59549, -0.080979, 0.218188], "rpy": [0.0, 0.0, -5.140801], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.26, 0.52], "pose": {"position": [0.59549, -0.080979, 0.948188], "rpy": [0.0, 0.0, -5.140801], "degrees": true}}
queries:
  - {"name": "window_02", "start": [-2.4414861902813705, 1.5325291003876615, 2.0033464723749392, -2.8470536236592965, -2.568710182175444, 2.613213304013832, 1.3628763874770735], "goal": [-1.7223015613829948, 0.6244616032573715, 1.7346597594021365, -1.8447918053788948, -2.690166699700521, 2.878627102617318, -1.3396606998638372]}
