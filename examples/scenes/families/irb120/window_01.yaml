# window problem 1 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.433729, 0.22336, 0.420478], "rpy": [0.0, 0.0, -2.02561], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.416226, -0.271536, 0.420478], "rpy": [0.0, 0.0, -2.02561], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.176374, 0.284912], "pose": {"position": [0.424978, -0.024088, 0.155917], "rpy": [0.0, 0.0, -2.02561], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.176374, 0.352749], "pose": {"position": [0.424978, -0.024088, 0.651122], "rpy": [0.0, 0.0, -2.02561], "degrees": true}}
queries:
  - {"name": "window_01", "start": [-0.6209226032801223, 0.07707556697773275, 1.1448427386686795, 2.5270721579162867, 1.2819028742219916, -4.171349138956956], "goal": [-0.10321920130089185, 0.43517505998479755, 0.2632581204908756, -0.10531353858234721, -0.7011704465754106, -5.423047840648508]}
