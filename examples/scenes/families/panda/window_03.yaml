# window problem 3 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.641579, 0.290146, 0.601335], "rpy": [0.0, 0.0, -6.242036], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.562207, -0.435526, 0.601335], "rpy": [0.0, 0.0, -6.242036], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.26, 0.42], "pose": {"position": [0.601893, -0.07269, 0.211335], "rpy": [0.0, 0.0, -6.242036], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.26, 0.52], "pose": {"position": [0.601893, -0.07269, 0.941335], "rpy": [0.0, 0.0, -6.242036], "degrees": true}}
queries:
  - {"name": "window_03", "start": [0.3216036760323887, -1.0259188805833672, -0.49338885879751915, -2.9523292285834097, -2.834285616279613, 2.6435106521548035, 1.525021980981799], "goal": [1.081205014176643, 1.7628, -2.028561485065798, -2.054111011057499, 2.6952535737911423, 2.2089409707664953, 2.6500881254091877]}
