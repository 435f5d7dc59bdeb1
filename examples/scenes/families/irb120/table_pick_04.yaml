# table_pick problem 4 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.452911, -0.003911, 0.201823], "rpy": [0.0, 0.0, -2.958177], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.499148, -0.011645, 0.262876], "rpy": [0.0, 0.0, -2.958177], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.473181, -0.153771, 0.262876], "rpy": [0.0, 0.0, -2.958177], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.432988, 0.119682, 0.262876], "rpy": [0.0, 0.0, -2.958177], "degrees": true}}
queries:
  - {"name": "table_pick_04", "start": [-0.433136859868, 0.19022997520281285, 0.15295732104016305, 5.0253834448970874e-17, 1.227609030551921, 6.69772403624628], "goal": [0.0001058008066466277, 0.5597511046463837, 0.471282450461952, 0.06029066397339478, -1.0318349647956309, 6.306237795765992]}
