# window problem 19 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.568556, 0.406469, 0.618194], "rpy": [0.0, 0.0, 6.218893], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.647635, -0.319235, 0.618194], "rpy": [0.0, 0.0, 6.218893], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.26, 0.42], "pose": {"position": [0.608095, 0.043617, 0.228194], "rpy": [0.0, 0.0, 6.218893], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.26, 0.52], "pose": {"position": [0.608095, 0.043617, 0.958194], "rpy": [0.0, 0.0, 6.218893], "degrees": true}}
queries:
  - {"name": "window_19", "start": [-0.812686845324165, -0.8150357385530392, 0.2711567525570878, -2.818289960417355, 2.1629471628096315, 2.2295222928495693, 1.1980486490886382], "goal": [-1.797212256495762, -1.7628, 1.120842261079801, -2.1407480751393946, 2.6978616242062903, 2.1710421833919997, 1.308607451470155]}
