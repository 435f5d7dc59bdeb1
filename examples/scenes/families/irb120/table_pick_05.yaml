# table_pick problem 5 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.431752, 0.035139, 0.19029], "rpy": [0.0, 0.0, 3.082594], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.476418, 0.004562, 0.251343], "rpy": [0.0, 0.0, 3.082594], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.460605, -0.166961, 0.251343], "rpy": [0.0, 0.0, 3.082594], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.405264, 0.16197, 0.251343], "rpy": [0.0, 0.0, 3.082594], "degrees": true}}
queries:
  - {"name": "table_pick_05", "start": [0.09718765486693232, -0.22643694919416638, 0.6597692707953238, 1.087511391244084e-15, 1.1374640051937397, 2.044939128803449], "goal": [-0.015245626581234076, 0.5308313014373974, 0.5420045942405806, -0.07855442701033806, -1.0741308663628593, 2.784093014319916]}
