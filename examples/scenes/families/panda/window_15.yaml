# window problem 15 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.621815, 0.319127, 0.613675], "rpy": [0.0, 0.0, -4.394902], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.565875, -0.408727, 0.613675], "rpy": [0.0, 0.0, -4.394902], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.26, 0.42], "pose": {"position": [0.593845, -0.0448, 0.223675], "rpy": [0.0, 0.0, -4.394902], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.26, 0.52], "pose": {"position": [0.593845, -0.0448, 0.953675], "rpy": [0.0, 0.0, -4.394902], "degrees": true}}
queries:
  - {"name": "window_15", "start": [0.11167841672890298, -1.2780084782471386, -0.15584585655161254, -2.967521921170466, -2.358287098691614, 2.940421703544034, 0.7792370492281545], "goal": [1.1135740548447286, 1.7628, -2.0389116703172125, -2.153870936146244, 2.7128644162795705, 2.1148928736071175, -2.177757998853583]}
