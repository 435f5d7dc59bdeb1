# table_pick problem 18 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.44608, -0.01565, 0.199045], "rpy": [0.0, 0.0, 0.594391], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.475676, 0.022833, 0.260098], "rpy": [0.0, 0.0, 0.594391], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.486589, -0.126698, 0.260098], "rpy": [0.0, 0.0, 0.594391], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.428746, 0.152853, 0.260098], "rpy": [0.0, 0.0, 0.594391], "degrees": true}}
queries:
  - {"name": "table_pick_18", "start": [-0.45247710206747677, 0.1508460284324793, 0.20063596321088703, -5.774251460875596e-16, 1.21931433515153, -2.1044704389512954], "goal": [0.061015387176929836, 0.5158231184555199, 0.5489183530208963, 0.0578828485679796, -1.0654518023367616, 0.13738858254778744]}
