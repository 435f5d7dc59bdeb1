# window problem 0 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.614551, 0.339744, 0.594756], "rpy": [0.0, 0.0, -1.885822], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.590529, -0.389861, 0.594756], "rpy": [0.0, 0.0, -1.885822], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.26, 0.42], "pose": {"position": [0.60254, -0.025058, 0.204756], "rpy": [0.0, 0.0, -1.885822], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.26, 0.52], "pose": {"position": [0.60254, -0.025058, 0.934756], "rpy": [0.0, 0.0, -1.885822], "degrees": true}}
queries:
  - {"name": "window_00", "start": [2.6882181902311855, 1.4506332032665705, -1.9668026439303163, -2.809418947367721, 2.6289514871906756, 3.0261711839007677, 2.327777422232144], "goal": [1.8387519886678976, -1.7628, -1.1433482635721146, -2.166360138063478, -2.706725967004767, 2.1842869239300415, 1.7890776254818612]}
