# table_under_pick problem 19 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.570458, -0.047032, 0.408048], "rpy": [0.0, 0.0, -4.366197], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.728977, 0.247017, 0.197756], "rpy": [0.0, 0.0, -4.366197], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.682497, -0.361738, 0.197756], "rpy": [0.0, 0.0, -4.366197], "degrees": true}}
queries:
  - {"name": "table_under_pick_19", "start": [0.07815682601775692, -0.1254915281701045, 0.20049237795871036, -7.365801791576066e-15, 1.495795477006293, 6.509466102823625], "goal": [-0.36154929622352305, 0.9790365065045764, 0.30840617975861256, -0.2965258227750361, -1.2991971584970918, 1.5744638748246744]}
