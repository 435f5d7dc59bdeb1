# bookshelf problem 15 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.502256, -0.031032, 0.090394], "rpy": [0.0, 0.0, -2.191719], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.502256, -0.031032, 0.293903], "rpy": [0.0, 0.0, -2.191719], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.502256, -0.031032, 0.497411], "rpy": [0.0, 0.0, -2.191719], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.502256, -0.031032, 0.70092], "rpy": [0.0, 0.0, -2.191719], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.512892, 0.246893, 0.395657], "rpy": [0.0, 0.0, -2.191719], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.491619, -0.308958, 0.395657], "rpy": [0.0, 0.0, -2.191719], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.54269, 0.624094], "pose": {"position": [0.610714, -0.035183, 0.395657], "rpy": [0.0, 0.0, -2.191719], "degrees": true}}
queries:
  - {"name": "bookshelf_15", "start": [0.31486171029048454, 0.9486998874366872, 0.3757541953338974, 0.3631774576672881, -1.3399389197038176, 0.11986476929679094], "goal": [-0.4611316516627185, 0.4376992955105667, 0.164544017474314, -0.671326068976524, -0.7205001551205709, 3.8007547640198633]}
