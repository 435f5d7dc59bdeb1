# bookshelf problem 19 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.725968, 0.004363, 0.167837], "rpy": [0.0, 0.0, 1.606306], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.725968, 0.004363, 0.467837], "rpy": [0.0, 0.0, 1.606306], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.725968, 0.004363, 0.767837], "rpy": [0.0, 0.0, 1.606306], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.725968, 0.004363, 1.067837], "rpy": [0.0, 0.0, 1.606306], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.714475, 0.414202, 0.617837], "rpy": [0.0, 0.0, 1.606306], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.737461, -0.405475, 0.617837], "rpy": [0.0, 0.0, 1.606306], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.8, 0.92], "pose": {"position": [0.885905, 0.008849, 0.617837], "rpy": [0.0, 0.0, 1.606306], "degrees": true}}
queries:
  - {"name": "bookshelf_19", "start": [-0.34927845626990434, -0.03617715648170946, 0.027185299030894484, -2.4136843169026587, 2.673460934611841, 2.277911214956225, 1.7790114885527584], "goal": [1.4366680993341967, 1.1296866406327648, -2.082418708888845, -2.18214571497171, 2.400847278651631, 2.2058435543635984, 0.7748046825989418]}
