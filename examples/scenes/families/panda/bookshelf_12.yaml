# bookshelf problem 12 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.731927, 0.019994, 0.153324], "rpy": [0.0, 0.0, 0.473433], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.731927, 0.019994, 0.453324], "rpy": [0.0, 0.0, 0.473433], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.731927, 0.019994, 0.753324], "rpy": [0.0, 0.0, 0.473433], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.731927, 0.019994, 1.053324], "rpy": [0.0, 0.0, 0.473433], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.728539, 0.42998, 0.603324], "rpy": [0.0, 0.0, 0.473433], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.735315, -0.389992, 0.603324], "rpy": [0.0, 0.0, 0.473433], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.8, 0.92], "pose": {"position": [0.891921, 0.021317, 0.603324], "rpy": [0.0, 0.0, 0.473433], "degrees": true}}
queries:
  - {"name": "bookshelf_12", "start": [1.5555152229657254, -1.7049911802695492, -1.1163093431646727, -2.0562447013506433, -2.3039906025802055, 2.504995474070103, 2.141604137339678], "goal": [-2.2212681167171744, -0.3476054496991152, 1.3745892777565725, -1.1386030224193593, 1.4482189967333925, 2.331925148214324, 1.2790277475277898]}
