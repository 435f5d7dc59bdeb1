# bookshelf problem 17 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.511749, -0.05281, 0.108563], "rpy": [0.0, 0.0, -4.224665], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.511749, -0.05281, 0.312072], "rpy": [0.0, 0.0, -4.224665], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.511749, -0.05281, 0.515581], "rpy": [0.0, 0.0, -4.224665], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.511749, -0.05281, 0.71909], "rpy": [0.0, 0.0, -4.224665], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.532238, 0.224563, 0.413826], "rpy": [0.0, 0.0, -4.224665], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.49126, -0.330183, 0.413826], "rpy": [0.0, 0.0, -4.224665], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.54269, 0.624094], "pose": {"position": [0.619992, -0.060805, 0.413826], "rpy": [0.0, 0.0, -4.224665], "degrees": true}}
queries:
  - {"name": "bookshelf_17", "start": [0.16623501958039164, 0.36068059528693613, 0.3092472165846485, 0.3753762883027437, -0.7053186713246677, -4.606751983191563], "goal": [0.27406679964479574, 0.7828023010187429, 0.3720878978682644, 0.3773343430635984, -1.181185850998955, -4.032458963936813]}
