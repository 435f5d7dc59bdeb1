# table_under_pick problem 5 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.560513, -0.0189, 0.403709], "rpy": [0.0, 0.0, -1.871865], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.706085, 0.281769, 0.193417], "rpy": [0.0, 0.0, -1.871865], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.686142, -0.328432, 0.193417], "rpy": [0.0, 0.0, -1.871865], "degrees": true}}
queries:
  - {"name": "table_under_pick_05", "start": [0.3558710972360226, -0.02883021494268526, 0.20564861090144407, -2.9477184903999856e-15, 1.393977930836119, -4.075828051362443], "goal": [0.24228180772055924, 1.0119611630005347, 0.30117811300168507, 0.28384954272322815, -1.3230246280245619, 1.4053941505129175]}
