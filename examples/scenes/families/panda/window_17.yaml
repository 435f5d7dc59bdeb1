# window problem 17 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.650099, 0.277666, 0.606198], "rpy": [0.0, 0.0, -7.363893], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.556535, -0.446313, 0.606198], "rpy": [0.0, 0.0, -7.363893], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.26, 0.42], "pose": {"position": [0.603317, -0.084323, 0.216198], "rpy": [0.0, 0.0, -7.363893], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.26, 0.52], "pose": {"position": [0.603317, -0.084323, 0.946198], "rpy": [0.0, 0.0, -7.363893], "degrees": true}}
queries:
  - {"name": "window_17", "start": [-0.16690301461477206, -1.2241025325924095, 0.41935523808961905, -2.7368972541114425, 2.1708114159878127, 3.2669698089569352, -1.1861817118691065], "goal": [1.4311090903860428, -0.7603150662143221, -1.3417371568425926, -1.9352384585997753, -2.5697653146267596, 2.724621868914738, 0.763043770830911]}
