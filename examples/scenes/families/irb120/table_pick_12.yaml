# table_pick problem 12 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.432409, 0.060967, 0.194481], "rpy": [0.0, 0.0, 7.117861], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.449649, 0.114837, 0.255534], "rpy": [0.0, 0.0, 7.117861], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.475061, -0.121016, 0.255534], "rpy": [0.0, 0.0, 7.117861], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.349796, 0.204074, 0.255534], "rpy": [0.0, 0.0, 7.117861], "degrees": true}}
queries:
  - {"name": "table_pick_12", "start": [-0.18121255845785236, 0.03547276787617283, 0.3795635241050762, 2.3641953448484473e-16, 1.1557600348136476, -4.99121572689211], "goal": [0.29572378388815096, 0.5341228065984375, 0.5884168990299516, 0.18986677237503385, -1.129582275982222, -4.352488726131976]}
