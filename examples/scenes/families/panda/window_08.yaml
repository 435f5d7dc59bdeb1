# window problem 8 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.62775, 0.33856, 0.592084], "rpy": [0.0, 0.0, -0.200303], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.625198, -0.391435, 0.592084], "rpy": [0.0, 0.0, -0.200303], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.26, 0.42], "pose": {"position": [0.626474, -0.026437, 0.202084], "rpy": [0.0, 0.0, -0.200303], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.26, 0.52], "pose": {"position": [0.626474, -0.026437, 0.932084], "rpy": [0.0, 0.0, -0.200303], "degrees": true}}
queries:
  - {"name": "window_08", "start": [-0.23764903384311287, -0.952112018459918, 0.2297827508422585, -2.8216775744938127, 2.8481189414699877, 2.7980751332208427, -2.8973], "goal": [1.360177427989097, 0.8770194907999042, -1.6783828468277813, -1.9511422315935443, 2.7030150916096503, 2.5528312543802834, 2.501597199220705]}
