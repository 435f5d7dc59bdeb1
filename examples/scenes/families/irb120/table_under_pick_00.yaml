# table_under_pick problem 0 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.575522, 0.074879, 0.419405], "rpy": [0.0, 0.0, 6.235821], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.677234, 0.393073, 0.209112], "rpy": [0.0, 0.0, 6.235821], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.74355, -0.213841, 0.209112], "rpy": [0.0, 0.0, 6.235821], "degrees": true}}
queries:
  - {"name": "table_under_pick_00", "start": [-0.12286621539217296, -0.16431987996811687, 0.1904758254719962, -9.776291452065684e-13, 1.5446403812947607, 4.5914594962795805], "goal": [0.47998320823897433, 0.9431908801285384, 0.27617260224217427, -2.748632690101363, 1.244217573848641, -2.312421556066484]}
