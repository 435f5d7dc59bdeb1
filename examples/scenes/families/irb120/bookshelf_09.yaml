# bookshelf problem 9 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.520537, 0.036224, 0.114256], "rpy": [0.0, 0.0, 4.439777], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.520537, 0.036224, 0.317765], "rpy": [0.0, 0.0, 4.439777], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.520537, 0.036224, 0.521274], "rpy": [0.0, 0.0, 4.439777], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.520537, 0.036224, 0.724782], "rpy": [0.0, 0.0, 4.439777], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.499007, 0.313518, 0.419519], "rpy": [0.0, 0.0, 4.439777], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.542067, -0.24107, 0.419519], "rpy": [0.0, 0.0, 4.439777], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.54269, 0.624094], "pose": {"position": [0.628749, 0.044626, 0.419519], "rpy": [0.0, 0.0, 4.439777], "degrees": true}}
queries:
  - {"name": "bookshelf_09", "start": [-0.15564310548583302, 0.34193736623225185, -0.30587752681355174, 1.7214759105939956, 0.23585401658981797, 6.276246071585359], "goal": [0.07853697921976549, 0.30723831829009585, 0.4138788694653761, 0.0015877237053309773, -0.7211178127714303, -3.3957533147425853]}
