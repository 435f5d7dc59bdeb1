# table_pick problem 14 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.449779, 0.01219, 0.18151], "rpy": [0.0, 0.0, -0.921346], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.434046, 0.061247, 0.242562], "rpy": [0.0, 0.0, -0.921346], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.456532, -0.140055, 0.242562], "rpy": [0.0, 0.0, -0.921346], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.384674, 0.147062, 0.242562], "rpy": [0.0, 0.0, -0.921346], "degrees": true}}
queries:
  - {"name": "table_pick_14", "start": [-0.2968380194399399, 0.28813798055168816, -0.08372690590179024, 2.2799035373225864e-16, 1.3663852521449988, 1.1040383764600308], "goal": [0.23395313541541635, 0.4752914291182248, 0.7213194498621288, 0.26777304491499543, -1.208792973511488, 4.269735303218698]}
