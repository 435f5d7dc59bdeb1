# table_pick problem 19 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.427412, 0.010107, 0.195949], "rpy": [0.0, 0.0, 0.954603], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.464498, 0.026032, 0.257002], "rpy": [0.0, 0.0, 0.954603], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.44319, -0.100327, 0.257002], "rpy": [0.0, 0.0, 0.954603], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.391401, 0.190985, 0.257002], "rpy": [0.0, 0.0, 0.954603], "degrees": true}}
queries:
  - {"name": "table_pick_19", "start": [-0.08059134289872735, 0.09463734374459878, 0.23770226958600946, 2.809558258159067e-15, 1.2384567134642859, 4.495108747836042], "goal": [0.07857590142022772, 0.4968569937104638, 0.6308944588407999, 0.06851192949685055, -1.128660464912109, -5.400311885662889]}
