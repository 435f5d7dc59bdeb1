# box problem 6 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.217076, 0.217076, 0.02], "pose": {"position": [0.354031, 0.011389, 0.013765], "rpy": [0.0, 0.0, -0.504421], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.245497, 0.012344, 0.081602], "rpy": [0.0, 0.0, -0.504421], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.462564, 0.010433, 0.081602], "rpy": [0.0, 0.0, -0.504421], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.354986, 0.119923, 0.081602], "rpy": [0.0, 0.0, -0.504421], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.353075, -0.097145, 0.081602], "rpy": [0.0, 0.0, -0.504421], "degrees": true}}
queries:
  - {"name": "box_06", "start": [-0.951094530314375, 0.39611092805215176, 0.4412467531424943, -4.370952877559053e-16, 0.7334386456002505, -1.9185971473670693], "goal": [0.09886942811885806, 1.024664670286955, 0.26110011916136017, 6.508509845962418e-16, 0.28503153734658154, -5.281551845621924]}
