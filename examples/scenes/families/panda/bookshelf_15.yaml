# bookshelf problem 15 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.740394, -0.045746, 0.133253], "rpy": [0.0, 0.0, -2.191719], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.740394, -0.045746, 0.433253], "rpy": [0.0, 0.0, -2.191719], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.740394, -0.045746, 0.733253], "rpy": [0.0, 0.0, -2.191719], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.740394, -0.045746, 1.033253], "rpy": [0.0, 0.0, -2.191719], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.756074, 0.363954, 0.583253], "rpy": [0.0, 0.0, -2.191719], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.724714, -0.455446, 0.583253], "rpy": [0.0, 0.0, -2.191719], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.8, 0.92], "pose": {"position": [0.900277, -0.051865, 0.583253], "rpy": [0.0, 0.0, -2.191719], "degrees": true}}
queries:
  - {"name": "bookshelf_15", "start": [2.109713958783959, -0.3320964812841892, -2.5692017617838583, -2.1254388484819833, 2.5396058644077195, 2.292660732951869, -0.6124968103846885], "goal": [1.2493721237973066, -0.7119769938664228, -1.330695256956847, -1.8078759771810975, -2.737076497403121, 3.0834500208005062, 0.8036010615247768]}
