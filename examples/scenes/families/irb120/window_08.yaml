# window problem 8 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.425842, 0.229667, 0.401648], "rpy": [0.0, 0.0, -0.200303], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.424111, -0.265535, 0.401648], "rpy": [0.0, 0.0, -0.200303], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.176374, 0.284912], "pose": {"position": [0.424976, -0.017934, 0.137086], "rpy": [0.0, 0.0, -0.200303], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.176374, 0.352749], "pose": {"position": [0.424976, -0.017934, 0.632291], "rpy": [0.0, 0.0, -0.200303], "degrees": true}}
queries:
  - {"name": "window_08", "start": [-0.0658699133686418, 0.0294674415760051, 1.10811702937048, -0.06870336274366343, -1.1384837010598465, 2.164559918613786], "goal": [-0.07688373253055156, 0.4934785283540413, 0.2380156818448361, -0.10962131149385121, -0.7344879296472697, -3.5936038825318914]}
