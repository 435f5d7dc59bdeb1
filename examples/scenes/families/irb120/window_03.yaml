# window problem 3 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.435223, 0.196824, 0.407923], "rpy": [0.0, 0.0, -6.242036], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.38138, -0.295445, 0.407923], "rpy": [0.0, 0.0, -6.242036], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.176374, 0.284912], "pose": {"position": [0.408302, -0.04931, 0.143361], "rpy": [0.0, 0.0, -6.242036], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.176374, 0.352749], "pose": {"position": [0.408302, -0.04931, 0.638566], "rpy": [0.0, 0.0, -6.242036], "degrees": true}}
queries:
  - {"name": "window_03", "start": [-0.052721858375770994, 0.16447914884550074, 1.1333028075115694, 0.05837982657930974, -1.298224353459953, -4.865681631026703], "goal": [-0.11686980370537418, 0.46294601303899435, 0.3083652023308088, -0.01136970131584899, -0.7713435207967563, 1.6576362629921122]}
