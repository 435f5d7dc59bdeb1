# bookshelf problem 7 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.752301, 0.064699, 0.141541], "rpy": [0.0, 0.0, 4.814567], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.752301, 0.064699, 0.441541], "rpy": [0.0, 0.0, 4.814567], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.752301, 0.064699, 0.741541], "rpy": [0.0, 0.0, 4.814567], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.752301, 0.064699, 1.041541], "rpy": [0.0, 0.0, 4.814567], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.717889, 0.473252, 0.591541], "rpy": [0.0, 0.0, 4.814567], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.786713, -0.343854, 0.591541], "rpy": [0.0, 0.0, 4.814567], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.8, 0.92], "pose": {"position": [0.911736, 0.078128, 0.591541], "rpy": [0.0, 0.0, 4.814567], "degrees": true}}
queries:
  - {"name": "bookshelf_07", "start": [-0.2585375461209482, 0.0003869492451360758, 0.11057090620586485, -1.312666188195532, 0.7474239049749729, 2.796543482532884, 1.4455710684683454], "goal": [1.8972932032555847, -0.316009906590603, -2.0694802212726824, -2.2654369318612764, 2.767889807333057, 2.3337676702606247, 0.9962489307481496]}
