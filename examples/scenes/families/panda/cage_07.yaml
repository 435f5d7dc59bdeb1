# cage problem 7 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.44, 0.44, 0.04], "pose": {"position": [0.711868, 0.069502, 0.085939], "rpy": [0.0, 0.0, 4.421004], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.868258, 0.252101, 0.405939], "rpy": [0.0, 0.0, 4.421004], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.894467, -0.086887, 0.405939], "rpy": [0.0, 0.0, 4.421004], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.529269, 0.225892, 0.405939], "rpy": [0.0, 0.0, 4.421004], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.555478, -0.113096, 0.405939], "rpy": [0.0, 0.0, 4.421004], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.38, 0.38, 0.02], "pose": {"position": [0.711868, 0.069502, 0.715939], "rpy": [0.0, 0.0, 4.421004], "degrees": true}}
queries:
  - {"name": "cage_07", "start": [2.4693806652374235, -0.24606112262284052, -2.5637735754064535, -0.5766117353518957, -0.18787375335926176, 0.7928418407462149, 2.0130784320828536], "goal": [-1.5182581235945611, -1.7628, 1.3680379128414686, -2.2675342847299738, 2.846666386567968, 2.3982603376752927, 0.5524247436786497]}
