# bookshelf problem 16 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.502581, -0.076699, 0.111932], "rpy": [0.0, 0.0, -7.651859], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.502581, -0.076699, 0.315441], "rpy": [0.0, 0.0, -7.651859], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.502581, -0.076699, 0.51895], "rpy": [0.0, 0.0, -7.651859], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.502581, -0.076699, 0.722458], "rpy": [0.0, 0.0, -7.651859], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.539615, 0.198953, 0.417195], "rpy": [0.0, 0.0, -7.651859], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.465547, -0.352351, 0.417195], "rpy": [0.0, 0.0, -7.651859], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.54269, 0.624094], "pose": {"position": [0.610152, -0.091151, 0.417195], "rpy": [0.0, 0.0, -7.651859], "degrees": true}}
queries:
  - {"name": "bookshelf_16", "start": [-0.44395421887087805, 0.3579970823306759, 0.3083128836760062, -0.47871230774508894, -0.7249390067816681, -2.9363286939826456], "goal": [-0.13334187503084038, 0.11825475463326202, -0.07122736350120686, 0.004430034013555306, -0.047027851904531626, -6.181501736047874]}
