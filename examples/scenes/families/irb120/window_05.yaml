# window problem 5 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.436062, 0.225207, 0.403682], "rpy": [0.0, 0.0, -4.998445], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.392915, -0.268115, 0.403682], "rpy": [0.0, 0.0, -4.998445], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.176374, 0.284912], "pose": {"position": [0.414489, -0.021454, 0.13912], "rpy": [0.0, 0.0, -4.998445], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.176374, 0.352749], "pose": {"position": [0.414489, -0.021454, 0.634325], "rpy": [0.0, 0.0, -4.998445], "degrees": true}}
queries:
  - {"name": "window_05", "start": [-0.5477176659225249, -0.1435304739271505, 1.08240027254593, -0.5512021284520366, -1.013170674489552, -0.754613657976393], "goal": [-0.060715269175376646, 0.44464330403072666, 0.3590482989609476, 0.03683487201135942, -0.8040306503862165, -3.7322753916149405]}
