# table_under_pick problem 0 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.848399, 0.110382, 0.618261], "rpy": [0.0, 0.0, 6.235821], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.04, 0.04, 0.58], "pose": {"position": [0.998336, 0.579444, 0.308261], "rpy": [0.0, 0.0, 6.235821], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.096095, -0.315231, 0.308261], "rpy": [0.0, 0.0, 6.235821], "degrees": true}}
queries:
  - {"name": "table_under_pick_00", "start": [-2.7540137565395697, -0.5053525842288394, 0.7867677239330177, -0.24563438392592857, 1.9044493381974008, 0.3712683515990306, 2.789328971865058], "goal": [0.41007009761119845, 0.2543892995092132, -0.05669326861681415, -2.288711544703163, -2.8453976142321484, 2.1526478807921987, -1.9260813502874807]}
