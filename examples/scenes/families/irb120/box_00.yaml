# box problem 0 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.217076, 0.217076, 0.02], "pose": {"position": [0.35992, 0.036199, 0.005337], "rpy": [0.0, 0.0, 6.129151], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.252002, 0.02461, 0.073173], "rpy": [0.0, 0.0, 6.129151], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.467838, 0.047788, 0.073173], "rpy": [0.0, 0.0, 6.129151], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.348331, 0.144117, 0.073173], "rpy": [0.0, 0.0, 6.129151], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.371509, -0.071719, 0.073173], "rpy": [0.0, 0.0, 6.129151], "degrees": true}}
queries:
  - {"name": "box_00", "start": [-0.8167390681530766, 0.5447696001106422, 0.0963999573813495, 1.6684854829579086e-16, 0.9296267693029047, -3.4774302825241428], "goal": [0.05576419492495027, 1.0428941978902344, 0.2925470326409674, -4.9656063988389295e-14, 0.2353550962636827, 4.312630726520429]}
