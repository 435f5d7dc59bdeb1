# bookshelf problem 11 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.730119, 0.072379, 0.151268], "rpy": [0.0, 0.0, 4.439249], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.730119, 0.072379, 0.451268], "rpy": [0.0, 0.0, 4.439249], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.730119, 0.072379, 0.751268], "rpy": [0.0, 0.0, 4.439249], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.730119, 0.072379, 1.051268], "rpy": [0.0, 0.0, 4.439249], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.698384, 0.481149, 0.601268], "rpy": [0.0, 0.0, 4.439249], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.761854, -0.336391, 0.601268], "rpy": [0.0, 0.0, 4.439249], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.8, 0.92], "pose": {"position": [0.889639, 0.084763, 0.601268], "rpy": [0.0, 0.0, 4.439249], "degrees": true}}
queries:
  - {"name": "bookshelf_11", "start": [-1.418099140343468, -0.6584872496066595, 1.697613114599556, -2.327754115586091, -2.8603734864558916, 2.411579036870312, -1.9708731235321137], "goal": [2.0127500226955206, 0.5228244455577549, -2.0862475286693254, -2.0347248466097843, 2.5285349166157274, 2.8016725660381567, 1.3928407631455038]}
