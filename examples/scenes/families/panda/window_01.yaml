# window problem 1 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.639377, 0.329263, 0.619843], "rpy": [0.0, 0.0, -2.02561], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.613574, -0.400281, 0.619843], "rpy": [0.0, 0.0, -2.02561], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.26, 0.42], "pose": {"position": [0.626475, -0.035509, 0.229843], "rpy": [0.0, 0.0, -2.02561], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.26, 0.52], "pose": {"position": [0.626475, -0.035509, 0.959843], "rpy": [0.0, 0.0, -2.02561], "degrees": true}}
queries:
  - {"name": "window_01", "start": [-0.913299884898359, -1.0964416946770303, 0.24923333903396278, -3.039994950362723, 2.120164073576799, 2.2309059679907928, 0.6448990875911544], "goal": [-1.6453138544792247, -0.8554045521489262, 1.3231856230556256, -1.9365676514152634, 2.513910839070032, 2.6642600709190396, 2.117782366792571]}
