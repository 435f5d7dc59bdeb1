# window problem 0 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.416889, 0.23047, 0.40346], "rpy": [0.0, 0.0, -1.885822], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.400593, -0.264467, 0.40346], "rpy": [0.0, 0.0, -1.885822], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.176374, 0.284912], "pose": {"position": [0.408741, -0.016999, 0.138899], "rpy": [0.0, 0.0, -1.885822], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.176374, 0.352749], "pose": {"position": [0.408741, -0.016999, 0.634104], "rpy": [0.0, 0.0, -1.885822], "degrees": true}}
queries:
  - {"name": "window_00", "start": [0.6047604424640605, -0.12480902206295931, 1.025414233610574, 0.7573543196385356, -1.0482690887124197, 0.17401678202199247], "goal": [-0.07530112963241216, 0.48211868658999646, 0.31660946917892424, -0.059127836302862335, -0.7996023591839351, -4.587068371325147]}
