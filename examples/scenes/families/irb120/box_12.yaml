# box problem 12 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.217076, 0.217076, 0.02], "pose": {"position": [0.390193, -0.012052, 0.000648], "rpy": [0.0, 0.0, 0.239956], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.281655, -0.012506, 0.068484], "rpy": [0.0, 0.0, 0.239956], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.49873, -0.011597, 0.068484], "rpy": [0.0, 0.0, 0.239956], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.389738, 0.096485, 0.068484], "rpy": [0.0, 0.0, 0.239956], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.390647, -0.120589, 0.068484], "rpy": [0.0, 0.0, 0.239956], "degrees": true}}
queries:
  - {"name": "box_12", "start": [-0.8459920494087192, 0.5346328222437621, 0.11651403330625698, -1.1305205683138355e-13, 0.9196494712448862, -1.018699690473346], "goal": [-0.09580704882514315, 1.045203677906204, 0.2989184386334753, 5.176744782659176e-12, 0.2266742102535144, 0.45418479957608604]}
