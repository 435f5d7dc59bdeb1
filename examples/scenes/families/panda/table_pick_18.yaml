# table_pick problem 18 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.657583, -0.023071, 0.29342], "rpy": [0.0, 0.0, 0.594391], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.03, "length": 0.14, "pose": {"position": [0.701212, 0.033659, 0.38342], "rpy": [0.0, 0.0, 0.594391], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.03, "length": 0.14, "pose": {"position": [0.717299, -0.18677, 0.38342], "rpy": [0.0, 0.0, 0.594391], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.03, "length": 0.14, "pose": {"position": [0.632031, 0.225326, 0.38342], "rpy": [0.0, 0.0, 0.594391], "degrees": true}}
queries:
  - {"name": "table_pick_18", "start": [0.6328239106808355, 0.19092046789083406, -1.2999208140584797, -1.0933491011964334, 0.20144133712228168, 1.1526508178209631, 1.6953994508523855], "goal": [-1.56789780023555, -1.7628, 1.3109363309267323, -2.413118593573789, 2.803247567088323, 2.2628644677612755, -1.7802515121531264]}
