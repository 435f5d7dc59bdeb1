# bookshelf problem 4 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.762954, -0.111291, 0.136343], "rpy": [0.0, 0.0, -7.188013], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.762954, -0.111291, 0.436343], "rpy": [0.0, 0.0, -7.188013], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.762954, -0.111291, 0.736343], "rpy": [0.0, 0.0, -7.188013], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.762954, -0.111291, 1.036343], "rpy": [0.0, 0.0, -7.188013], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.814255, 0.295487, 0.586343], "rpy": [0.0, 0.0, -7.188013], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.711652, -0.518069, 0.586343], "rpy": [0.0, 0.0, -7.188013], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.8, 0.92], "pose": {"position": [0.921696, -0.131311, 0.586343], "rpy": [0.0, 0.0, -7.188013], "degrees": true}}
queries:
  - {"name": "bookshelf_04", "start": [2.7870381786504086, -0.26376913962045495, -2.5078198674811203, -2.2498824475844814, -2.6834176155141205, 2.1349510804406013, -2.3664747068504854], "goal": [-1.608386680866519, -0.6434618614966532, 1.5040583522367534, -1.6105211807594793, 2.8692823790900532, 3.1550357114455476, 2.277561109053496]}
