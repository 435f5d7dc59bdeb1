# table_pick problem 16 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.433361, -0.058882, 0.185801], "rpy": [0.0, 0.0, -6.84095], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.382576, -0.042672, 0.246854], "rpy": [0.0, 0.0, -6.84095], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.349855, -0.214096, 0.246854], "rpy": [0.0, 0.0, -6.84095], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.474329, 0.102604, 0.246854], "rpy": [0.0, 0.0, -6.84095], "degrees": true}}
queries:
  - {"name": "table_pick_16", "start": [-0.03071840906112473, -0.18866937819790922, 0.5278993367306328, -1.0995994985232043e-16, 1.2315663682621727, 3.641036891753841], "goal": [-0.12878140355513173, 0.33877202114655924, 0.9296965973672925, -0.009830109742800415, -1.268482351621369, 2.646573226353899]}
