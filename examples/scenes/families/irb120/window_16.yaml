# window problem 16 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.413463, 0.249379, 0.411251], "rpy": [0.0, 0.0, 2.143342], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.431984, -0.24548, 0.411251], "rpy": [0.0, 0.0, 2.143342], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.176374, 0.284912], "pose": {"position": [0.422723, 0.00195, 0.14669], "rpy": [0.0, 0.0, 2.143342], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.176374, 0.352749], "pose": {"position": [0.422723, 0.00195, 0.641895], "rpy": [0.0, 0.0, 2.143342], "degrees": true}}
queries:
  - {"name": "window_16", "start": [0.5424619027112813, -0.07609015154113061, 0.9151190998092406, 0.6390878145003714, -0.9462100916905517, -3.141744129644862], "goal": [0.056322046326879226, 0.48495332932257995, 0.3551798906831989, 0.025394181370490966, -0.8402934854992109, 1.1974918120916482]}
