# window problem 14 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.613764, 0.358068, 0.603421], "rpy": [0.0, 0.0, -1.796979], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.590873, -0.371573, 0.603421], "rpy": [0.0, 0.0, -1.796979], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.26, 0.42], "pose": {"position": [0.602318, -0.006753, 0.213421], "rpy": [0.0, 0.0, -1.796979], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.26, 0.52], "pose": {"position": [0.602318, -0.006753, 0.943421], "rpy": [0.0, 0.0, -1.796979], "degrees": true}}
queries:
  - {"name": "window_14", "start": [-2.2285764786302917, 1.7628, 2.152218720288705, -2.600597204059353, -1.9765525771111896, 2.515472022660369, 1.4436612389242054], "goal": [2.0438281465223422, 0.2734786634635599, -2.1162298515489377, -1.8894853617545628, 2.8475501876287814, 2.9458086586451806, 0.26615419991738454]}
