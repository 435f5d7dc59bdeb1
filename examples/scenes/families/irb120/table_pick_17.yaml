# table_pick problem 17 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.419961, -0.013476, 0.196201], "rpy": [0.0, 0.0, -3.494997], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.370582, -0.019947, 0.257253], "rpy": [0.0, 0.0, -3.494997], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.450177, -0.195858, 0.257253], "rpy": [0.0, 0.0, -3.494997], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.448943, 0.092224, 0.257253], "rpy": [0.0, 0.0, -3.494997], "degrees": true}}
queries:
  - {"name": "table_pick_17", "start": [0.3696448662431108, -0.051406479148484695, 0.5716459704102858, -2.426661642428288e-16, 1.0505568355330954, -2.0358761972526165], "goal": [-0.05379981377655302, 0.21579665829792527, 0.9864220724211669, 0.007717684645590296, -1.2022287399799736, -4.759799231326474]}
