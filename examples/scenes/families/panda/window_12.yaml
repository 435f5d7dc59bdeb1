# window problem 12 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.632842, 0.364848, 0.597155], "rpy": [0.0, 0.0, -1.344317], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.615716, -0.364951, 0.597155], "rpy": [0.0, 0.0, -1.344317], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.26, 0.42], "pose": {"position": [0.624279, -5.1e-05, 0.207155], "rpy": [0.0, 0.0, -1.344317], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.26, 0.52], "pose": {"position": [0.624279, -5.1e-05, 0.937155], "rpy": [0.0, 0.0, -1.344317], "degrees": true}}
queries:
  - {"name": "window_12", "start": [-0.6225774597434061, -1.7544571967199019, 1.1018087395862568, -2.929291505806405, 2.148769454942234, 2.658031739807514, -0.6735537952040986], "goal": [1.5784498536289846, -0.9151883774900432, -1.3306953613610855, -2.0172565610834408, -2.6139544087054953, 2.6079629886074147, -0.43706952869247434]}
