# table_under_pick problem 12 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.563336, -0.079887, 0.397297], "rpy": [0.0, 0.0, -6.412743], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.732254, 0.208313, 0.187004], "rpy": [0.0, 0.0, -6.412743], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.664064, -0.398393, 0.187004], "rpy": [0.0, 0.0, -6.412743], "degrees": true}}
queries:
  - {"name": "table_under_pick_12", "start": [-0.2236077019580252, -0.02301628467008344, 0.20272059437445028, 2.200520590748915e-16, 1.3910920170905299, 1.2137945738065754], "goal": [-0.19100349133525957, 0.9508920655116317, 0.32252735114866776, -0.08269413185456936, -1.2743770374999996, -3.6852898198965494]}
