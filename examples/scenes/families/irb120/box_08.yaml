# box problem 8 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.217076, 0.217076, 0.02], "pose": {"position": [0.362056, -0.025269, 0.018407], "rpy": [0.0, 0.0, -3.853663], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.253763, -0.017975, 0.086243], "rpy": [0.0, 0.0, -3.853663], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.470348, -0.032564, 0.086243], "rpy": [0.0, 0.0, -3.853663], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.36935, 0.083023, 0.086243], "rpy": [0.0, 0.0, -3.853663], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.354761, -0.133562, 0.086243], "rpy": [0.0, 0.0, -3.853663], "degrees": true}}
queries:
  - {"name": "box_08", "start": [-0.975384660100004, 0.3438585814326673, 0.3874874548391159, -2.2348302126239957e-12, 0.8394502905218904, 3.413132169518849], "goal": [-0.006002952919270191, 1.066147837443158, 0.21816842093985223, 1.4344599602916902e-14, 0.2864800684118857, 0.6416141664999295]}
