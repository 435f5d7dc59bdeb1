# window problem 5 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.642816, 0.331986, 0.595082], "rpy": [0.0, 0.0, -4.998445], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.579212, -0.395238, 0.595082], "rpy": [0.0, 0.0, -4.998445], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.26, 0.42], "pose": {"position": [0.611014, -0.031626, 0.205082], "rpy": [0.0, 0.0, -4.998445], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.26, 0.52], "pose": {"position": [0.611014, -0.031626, 0.935082], "rpy": [0.0, 0.0, -4.998445], "degrees": true}}
queries:
  - {"name": "window_05", "start": [0.4823015276587966, -1.5294944726818298, -1.0477052492010106, -2.7782663310515234, -2.142238047882773, 2.8531527931715623, -2.3642259475509646], "goal": [1.3456378059499083, -0.320784755458113, -1.3276865768478665, -1.89670197489089, -2.7577018431044085, 2.8384547550486916, 1.3166574012834031]}
