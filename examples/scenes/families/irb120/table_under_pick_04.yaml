# table_under_pick problem 4 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.571247, -0.047628, 0.40761], "rpy": [0.0, 0.0, -4.403254], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.729955, 0.246318, 0.197317], "rpy": [0.0, 0.0, -4.403254], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.683082, -0.362406, 0.197317], "rpy": [0.0, 0.0, -4.403254], "degrees": true}}
queries:
  - {"name": "table_under_pick_04", "start": [-0.3702234357849408, -0.13266055560408965, 0.30228479552001397, 4.8980126025330083e-17, 1.401172086878972, 2.90970098940345], "goal": [-0.2584136924497258, 1.0084088682665284, 0.31156090298251476, -0.18729332605308438, -1.3241791019223772, 1.4382610806335965]}
