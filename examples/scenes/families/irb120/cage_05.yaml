# cage problem 5 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.29848, 0.29848, 0.027135], "pose": {"position": [0.462705, -0.024446, 0.057406], "rpy": [0.0, 0.0, -2.263378], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.582491, 0.086232, 0.274482], "rpy": [0.0, 0.0, -2.263378], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.573383, -0.144232, 0.274482], "rpy": [0.0, 0.0, -2.263378], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.352028, 0.09534, 0.274482], "rpy": [0.0, 0.0, -2.263378], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.342919, -0.135123, 0.274482], "rpy": [0.0, 0.0, -2.263378], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.257778, 0.257778, 0.02], "pose": {"position": [0.462705, -0.024446, 0.484775], "rpy": [0.0, 0.0, -2.263378], "degrees": true}}
queries:
  - {"name": "cage_05", "start": [0.21448827353063962, -0.0638438715416507, 0.1602222534279378, -1.9930097774882894e-16, 1.4744179449086094, -2.020325462772713], "goal": [-0.0925104245243401, 0.5849119707582607, 0.5979813015894369, -0.05725234798722268, -1.1834671096309022, -6.719423642186284]}
