# table_pick problem 15 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.426726, 0.066927, 0.185309], "rpy": [0.0, 0.0, 7.945144], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.446905, 0.070248, 0.246361], "rpy": [0.0, 0.0, 7.945144], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.404743, -0.130573, 0.246361], "rpy": [0.0, 0.0, 7.945144], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.343154, 0.250239, 0.246361], "rpy": [0.0, 0.0, 7.945144], "degrees": true}}
queries:
  - {"name": "table_pick_15", "start": [0.04832840317227066, -0.04921189780909159, 0.3114594114097284, 5.221175120872254e-12, 1.3085488131887633, 5.781808371894288], "goal": [0.1448233664404806, 0.4847819269670967, 0.673187711783732, 0.006718877089513815, -1.1579779337310352, 1.9619511679713435]}
