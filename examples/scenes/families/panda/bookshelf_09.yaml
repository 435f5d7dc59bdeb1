# bookshelf problem 9 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.767343, 0.053399, 0.168429], "rpy": [0.0, 0.0, 4.439777], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.767343, 0.053399, 0.468429], "rpy": [0.0, 0.0, 4.439777], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.767343, 0.053399, 0.768429], "rpy": [0.0, 0.0, 4.439777], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.767343, 0.053399, 1.068429], "rpy": [0.0, 0.0, 4.439777], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.735605, 0.462169, 0.618429], "rpy": [0.0, 0.0, 4.439777], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.799082, -0.355371, 0.618429], "rpy": [0.0, 0.0, 4.439777], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.8, 0.92], "pose": {"position": [0.926863, 0.065785, 0.618429], "rpy": [0.0, 0.0, 4.439777], "degrees": true}}
queries:
  - {"name": "bookshelf_09", "start": [-2.3969003768991075, -0.22780127279920317, 2.092269518685004, -1.1396531656696227, 1.0115604636362876, 2.709091727420982, -1.3936302069446198], "goal": [1.0305213210478281, -0.09911967062933352, -0.6637081524604596, -1.8356164704708902, -2.1673852365213135, 2.787224686506422, -1.680428401112343]}
