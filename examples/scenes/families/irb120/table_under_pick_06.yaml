# table_under_pick problem 6 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.565177, -0.053823, 0.400986], "rpy": [0.0, 0.0, -4.825784], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.726049, 0.238944, 0.190694], "rpy": [0.0, 0.0, -4.825784], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.674688, -0.369418, 0.190694], "rpy": [0.0, 0.0, -4.825784], "degrees": true}}
queries:
  - {"name": "table_under_pick_06", "start": [-0.24415618211532922, -0.20329750112932635, 0.34604524631810596, -6.703491470289989e-16, 1.4280485816061166, -0.5870321828454883], "goal": [-0.216073922194351, 0.9334303791408498, 0.34268575456112826, -0.1377141994457074, -1.278749422395429, 4.829015059789584]}
