# bookshelf problem 7 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.510333, 0.043889, 0.096016], "rpy": [0.0, 0.0, 4.814567], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.510333, 0.043889, 0.299525], "rpy": [0.0, 0.0, 4.814567], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.510333, 0.043889, 0.503034], "rpy": [0.0, 0.0, 4.814567], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.510333, 0.043889, 0.706543], "rpy": [0.0, 0.0, 4.814567], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.486989, 0.321037, 0.40128], "rpy": [0.0, 0.0, 4.814567], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.533676, -0.233258, 0.40128], "rpy": [0.0, 0.0, 4.814567], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.54269, 0.624094], "pose": {"position": [0.618488, 0.052999, 0.40128], "rpy": [0.0, 0.0, 4.814567], "degrees": true}}
queries:
  - {"name": "bookshelf_07", "start": [-0.2069553702592502, 0.25051083348161923, -0.1983730675409395, -1.398509651077163, -0.29548889815786283, 5.90990248844623], "goal": [0.3485147036850665, 0.8803270630030858, 0.3310415014132961, 0.2816274790674959, -1.2244028287193873, -1.474660381338624]}
