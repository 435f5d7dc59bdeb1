# table_under_pick problem 1 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.563875, 0.044947, 0.41856], "rpy": [0.0, 0.0, 5.578401], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.669231, 0.361953, 0.208268], "rpy": [0.0, 0.0, 5.578401], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.728579, -0.245682, 0.208268], "rpy": [0.0, 0.0, 5.578401], "degrees": true}}
queries:
  - {"name": "table_under_pick_01", "start": [0.5319020711795707, -0.06962194873400188, 0.1326513291333127, 1.6753799506454768e-16, 1.5077669463955856, 2.241203382192315], "goal": [0.31479589705624195, 0.9469287157766327, 0.37670960565319844, 0.22402652662458888, -1.3295749319265, 1.434194887541606]}
