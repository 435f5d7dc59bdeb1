# bookshelf problem 10 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.771606, -0.014335, 0.152541], "rpy": [0.0, 0.0, -2.635396], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.771606, -0.014335, 0.452541], "rpy": [0.0, 0.0, -2.635396], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.771606, -0.014335, 0.752541], "rpy": [0.0, 0.0, -2.635396], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.771606, -0.014335, 1.052541], "rpy": [0.0, 0.0, -2.635396], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.790458, 0.395231, 0.602541], "rpy": [0.0, 0.0, -2.635396], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.752754, -0.423901, 0.602541], "rpy": [0.0, 0.0, -2.635396], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.8, 0.92], "pose": {"position": [0.931437, -0.021692, 0.602541], "rpy": [0.0, 0.0, -2.635396], "degrees": true}}
queries:
  - {"name": "bookshelf_10", "start": [-1.9735052602253809, -0.41978341244561124, 2.1634502552521147, -2.2336607574186713, -2.787371422358174, 2.298914528051183, -2.5330851914158434], "goal": [1.6519981274950413, -1.699647191808287, -1.0878201415606974, -1.9395378629733764, -2.345414124095987, 2.467269166338028, -1.183966803289078]}
