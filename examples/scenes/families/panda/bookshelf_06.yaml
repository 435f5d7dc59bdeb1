# bookshelf problem 6 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.766856, -0.008528, 0.131521], "rpy": [0.0, 0.0, -0.226474], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.766856, -0.008528, 0.431521], "rpy": [0.0, 0.0, -0.226474], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.766856, -0.008528, 0.731521], "rpy": [0.0, 0.0, -0.226474], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.766856, -0.008528, 1.031521], "rpy": [0.0, 0.0, -0.226474], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.768477, 0.401469, 0.581521], "rpy": [0.0, 0.0, -0.226474], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.765236, -0.418525, 0.581521], "rpy": [0.0, 0.0, -0.226474], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.8, 0.92], "pose": {"position": [0.926855, -0.009161, 0.581521], "rpy": [0.0, 0.0, -0.226474], "degrees": true}}
queries:
  - {"name": "bookshelf_06", "start": [0.14910142804707371, 0.12022239948357502, 0.20842219445954493, -1.2454224611011584, -1.0883114142595856, 2.732732754399785, -1.6827872719839119], "goal": [-0.07100516279221421, -0.12088001846367721, -0.05502418689197358, -1.8532010741026916, 2.4896523009144587, 2.9401889052568695, 1.0190535551687827]}
