# window problem 10 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.42982, 0.194723, 0.407005], "rpy": [0.0, 0.0, -4.890019], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.387607, -0.298679, 0.407005], "rpy": [0.0, 0.0, -4.890019], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.176374, 0.284912], "pose": {"position": [0.408714, -0.051978, 0.142444], "rpy": [0.0, 0.0, -4.890019], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.176374, 0.352749], "pose": {"position": [0.408714, -0.051978, 0.637649], "rpy": [0.0, 0.0, -4.890019], "degrees": true}}
queries:
  - {"name": "window_10", "start": [0.38613864231941836, -0.11358787288659729, 1.1356823411489043, 0.5386205317110013, -1.087531222341329, -0.5105414178000283], "goal": [-0.13473186842852583, 0.4451585960923632, 0.3917516621598101, -0.0664608733942885, -0.838009348820789, 2.7345365313088004]}
