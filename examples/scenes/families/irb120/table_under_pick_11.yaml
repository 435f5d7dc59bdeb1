# table_under_pick problem 11 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.588666, 0.063276, 0.396442], "rpy": [0.0, 0.0, 5.759654], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.693019, 0.380614, 0.18615], "rpy": [0.0, 0.0, 5.759654], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.754288, -0.22683, 0.18615], "rpy": [0.0, 0.0, 5.759654], "degrees": true}}
queries:
  - {"name": "table_under_pick_11", "start": [-0.15334976587210708, 0.096058036803086, 0.005633062244215066, 3.653034636887624e-13, 1.4691052277469279, -4.4431903730659], "goal": [0.15994823668690947, 1.0499654535264993, 0.20070830157910202, 0.0625956838341193, -1.2512588557825362, -5.944747358467011]}
