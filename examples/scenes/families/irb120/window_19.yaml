# window problem 19 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.385687, 0.275733, 0.41936], "rpy": [0.0, 0.0, 6.218893], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.439331, -0.216557, 0.41936], "rpy": [0.0, 0.0, 6.218893], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.176374, 0.284912], "pose": {"position": [0.412509, 0.029588, 0.154798], "rpy": [0.0, 0.0, 6.218893], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.176374, 0.352749], "pose": {"position": [0.412509, 0.029588, 0.650003], "rpy": [0.0, 0.0, 6.218893], "degrees": true}}
queries:
  - {"name": "window_19", "start": [-0.4751599490805073, 0.13652871103074854, 0.9745213293155311, -0.6351261815965075, -1.191514381646905, -0.3205160203962442], "goal": [0.0985564637941084, 0.4593951425854098, 0.31113148720065875, -0.014333326127393485, -0.7705779699652177, 3.4591095739591253]}
