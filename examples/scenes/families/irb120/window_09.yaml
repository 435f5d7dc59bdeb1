# window problem 9 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.423615, 0.258309, 0.396804], "rpy": [0.0, 0.0, 0.459362], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.427585, -0.236879, 0.396804], "rpy": [0.0, 0.0, 0.459362], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.176374, 0.284912], "pose": {"position": [0.4256, 0.010715, 0.132242], "rpy": [0.0, 0.0, 0.459362], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.176374, 0.352749], "pose": {"position": [0.4256, 0.010715, 0.627447], "rpy": [0.0, 0.0, 0.459362], "degrees": true}}
queries:
  - {"name": "window_09", "start": [-0.12626592945480608, 0.07547765826095985, 1.0209510543693858, -0.15071337448256955, -1.1010457755916216, -4.9381299488469965], "goal": [-0.007338981688276619, 0.5072596704202108, 0.27136081490652175, -0.02186410618009917, -0.778739993846381, -5.075572827240742]}
