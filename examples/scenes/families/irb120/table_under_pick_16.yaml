# table_under_pick problem 16 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.564851, 0.055009, 0.406929], "rpy": [0.0, 0.0, 4.393673], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.676739, 0.369769, 0.196637], "rpy": [0.0, 0.0, 4.393673], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.723511, -0.238964, 0.196637], "rpy": [0.0, 0.0, 4.393673], "degrees": true}}
queries:
  - {"name": "table_under_pick_16", "start": [0.19025759829199046, 0.01276449186905669, 0.05394337787045253, -1.512529793253059e-16, 1.5040884570553872, -2.43098417479496], "goal": [-0.07544855256877035, 0.9116510421500726, 0.3743361074517703, -0.15841426832664746, -1.2893669191811956, 3.4051893055496665]}
