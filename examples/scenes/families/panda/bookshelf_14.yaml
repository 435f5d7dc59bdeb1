# bookshelf problem 14 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.744155, 0.018762, 0.131793], "rpy": [0.0, 0.0, 0.98248], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.744155, 0.018762, 0.431793], "rpy": [0.0, 0.0, 0.98248], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.744155, 0.018762, 0.731793], "rpy": [0.0, 0.0, 0.98248], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.744155, 0.018762, 1.031793], "rpy": [0.0, 0.0, 0.98248], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.737125, 0.428702, 0.581793], "rpy": [0.0, 0.0, 0.98248], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.751185, -0.391178, 0.581793], "rpy": [0.0, 0.0, 0.98248], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.8, 0.92], "pose": {"position": [0.904131, 0.021505, 0.581793], "rpy": [0.0, 0.0, 0.98248], "degrees": true}}
queries:
  - {"name": "bookshelf_14", "start": [1.655507643074134, 0.5753651338095543, -1.3930747334794105, -2.342968590376883, -2.799470987433555, 2.37742851448129, 2.2695459939026175], "goal": [-1.4461063414119466, -0.4396736588280599, 1.382406399127367, -2.207606112133332, -0.16219575550126553, 3.738637884219383, -2.2136058250479547]}
