# box problem 0 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.32, 0.32, 0.02], "pose": {"position": [0.530572, 0.053362, 0.007868], "rpy": [0.0, 0.0, 6.129151], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.371486, 0.036279, 0.107868], "rpy": [0.0, 0.0, 6.129151], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.689657, 0.070445, 0.107868], "rpy": [0.0, 0.0, 6.129151], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.513488, 0.212448, 0.107868], "rpy": [0.0, 0.0, 6.129151], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.547655, -0.105723, 0.107868], "rpy": [0.0, 0.0, 6.129151], "degrees": true}}
queries:
  - {"name": "box_00", "start": [2.74368777246148, -1.6480570191755797, 0.43601351139405575, -1.3268252067079362, 2.1790552065036706, 0.5387881838411325, -0.05677791238172951], "goal": [1.9983489902174731, -1.7628, -1.5335475262519283, -2.0766033374452193, -1.7217577305955911, 1.4460366149550141, -0.7969020885374397]}
