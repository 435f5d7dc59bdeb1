# bookshelf problem 3 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.731495, -0.035004, 0.132081], "rpy": [0.0, 0.0, -2.353522], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.731495, -0.035004, 0.432081], "rpy": [0.0, 0.0, -2.353522], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.731495, -0.035004, 0.732081], "rpy": [0.0, 0.0, -2.353522], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.731495, -0.035004, 1.032081], "rpy": [0.0, 0.0, -2.353522], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.748332, 0.37465, 0.582081], "rpy": [0.0, 0.0, -2.353522], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.714659, -0.444659, 0.582081], "rpy": [0.0, 0.0, -2.353522], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.8, 0.92], "pose": {"position": [0.89136, -0.041575, 0.582081], "rpy": [0.0, 0.0, -2.353522], "degrees": true}}
queries:
  - {"name": "bookshelf_03", "start": [-0.7437037365754846, 0.9711530722420106, 2.2475740431276052, -1.4530395588919403, -2.2502647365470394, 1.8822683864887773, -1.2307991538130298], "goal": [-1.1503949066187082, -0.5098514636385418, 1.1223706534202127, -2.2875024285882555, -0.07947614605116265, 3.640403169899943, -2.301401907161646]}
