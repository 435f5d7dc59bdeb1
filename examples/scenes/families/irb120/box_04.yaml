# box problem 4 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.217076, 0.217076, 0.02], "pose": {"position": [0.390738, 0.035764, -0.000583], "rpy": [0.0, 0.0, 4.271729], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.282502, 0.027679, 0.067253], "rpy": [0.0, 0.0, 4.271729], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.498975, 0.043848, 0.067253], "rpy": [0.0, 0.0, 4.271729], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.382654, 0.144, 0.067253], "rpy": [0.0, 0.0, 4.271729], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.398823, -0.072473, 0.067253], "rpy": [0.0, 0.0, 4.271729], "degrees": true}}
queries:
  - {"name": "box_04", "start": [-0.662740448652914, 0.506877954747913, 0.40824980900167046, -3.7514213042829115e-16, 0.6556685630453132, 4.862046551241461], "goal": [0.06702353276858228, 1.1204833822920277, 0.21700307364110347, 6.99010825045939e-11, 0.2333098708382481, -2.616108724296428]}
