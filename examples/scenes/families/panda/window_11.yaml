# window problem 11 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.603815, 0.338581, 0.591539], "rpy": [0.0, 0.0, -2.150088], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.576427, -0.390905, 0.591539], "rpy": [0.0, 0.0, -2.150088], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.26, 0.42], "pose": {"position": [0.590121, -0.026162, 0.201539], "rpy": [0.0, 0.0, -2.150088], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.26, 0.52], "pose": {"position": [0.590121, -0.026162, 0.931539], "rpy": [0.0, 0.0, -2.150088], "degrees": true}}
queries:
  - {"name": "window_11", "start": [-0.1440601540515287, -1.1846852958429188, -0.5301347655413677, -2.726367102527532, -1.9897622258075804, 3.45435888701582, -2.0554754530237074], "goal": [-1.4463124771529667, 1.4157378430059377, 1.9356395059531892, -2.036790755714991, -2.5448875622415303, 2.409980405459523, 1.4707740872966584]}
