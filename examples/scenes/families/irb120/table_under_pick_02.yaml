# table_under_pick problem 2 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.564755, 0.076447, 0.396844], "rpy": [0.0, 0.0, 6.107257], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.66718, 0.394412, 0.186551], "rpy": [0.0, 0.0, 6.107257], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.732134, -0.212649, 0.186551], "rpy": [0.0, 0.0, 6.107257], "degrees": true}}
queries:
  - {"name": "table_under_pick_02", "start": [-0.026193662123973283, -0.20746106262162078, 0.3772857759912329, 4.217068307487332e-16, 1.4009716134252845, -0.3232519358277737], "goal": [0.23687223353901515, 0.9467050401252529, 0.38633991559806447, 0.1340069972710464, -1.335098113736966, 3.275863424035571]}
