# table_under_pick problem 15 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.555497, -0.046195, 0.401481], "rpy": [0.0, 0.0, -4.240437], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.71337, 0.248201, 0.191189], "rpy": [0.0, 0.0, -4.240437], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.668226, -0.360654, 0.191189], "rpy": [0.0, 0.0, -4.240437], "degrees": true}}
queries:
  - {"name": "table_under_pick_15", "start": [-0.20891402656097705, -0.10086152099935043, 0.2726656317134324, 2.1062547583041027e-16, 1.3989922160808146, -4.8448553083382855], "goal": [-0.18191132302495833, 1.0211004061416338, 0.38473271499631995, -0.10937499394355886, -1.4068012258117857, -1.7171845564207147]}
