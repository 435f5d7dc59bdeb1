# window problem 7 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.400944, 0.253869, 0.412865], "rpy": [0.0, 0.0, 0.032473], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.401225, -0.241335, 0.412865], "rpy": [0.0, 0.0, 0.032473], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.176374, 0.284912], "pose": {"position": [0.401085, 0.006267, 0.148303], "rpy": [0.0, 0.0, 0.032473], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.176374, 0.352749], "pose": {"position": [0.401085, 0.006267, 0.643508], "rpy": [0.0, 0.0, 0.032473], "degrees": true}}
queries:
  - {"name": "window_07", "start": [0.3665762040222907, -0.19056492349462734, 1.0475096357861355, 0.46930096080143435, -0.9129915616177304, 1.5108983327332528], "goal": [0.008613252639823472, 0.371756652229833, 0.4153894797448677, 0.01135937876810025, -0.7871783913391877, -1.9577254339294585]}
