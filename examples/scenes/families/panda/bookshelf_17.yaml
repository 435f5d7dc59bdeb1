# bookshelf problem 17 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.754388, -0.077849, 0.160037], "rpy": [0.0, 0.0, -4.224665], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.754388, -0.077849, 0.460037], "rpy": [0.0, 0.0, -4.224665], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.754388, -0.077849, 0.760037], "rpy": [0.0, 0.0, -4.224665], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.754388, -0.077849, 1.060037], "rpy": [0.0, 0.0, -4.224665], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.784592, 0.331037, 0.610037], "rpy": [0.0, 0.0, -4.224665], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.724184, -0.486735, 0.610037], "rpy": [0.0, 0.0, -4.224665], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.8, 0.92], "pose": {"position": [0.913953, -0.089636, 0.610037], "rpy": [0.0, 0.0, -4.224665], "degrees": true}}
queries:
  - {"name": "bookshelf_17", "start": [-2.509478172835844, 0.13301604954688642, 2.633134879861102, -1.8786134516693358, -2.3555445888861035, 2.855934139780169, 1.9220193383159647], "goal": [1.6621335193235554, 1.0132627895965471, -1.4358053878188837, -2.1369123810206276, -2.6411657185542063, 2.667829045589249, 1.9437119396318017]}
