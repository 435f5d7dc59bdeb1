# box problem 10 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.32, 0.32, 0.02], "pose": {"position": [0.568064, -0.015273, 0.0096], "rpy": [0.0, 0.0, 0.611214], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.408073, -0.01698, 0.1096], "rpy": [0.0, 0.0, 0.611214], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.728055, -0.013566, 0.1096], "rpy": [0.0, 0.0, 0.611214], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.566357, 0.144718, 0.1096], "rpy": [0.0, 0.0, 0.611214], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.569771, -0.175264, 0.1096], "rpy": [0.0, 0.0, 0.611214], "degrees": true}}
queries:
  - {"name": "box_10", "start": [-1.4816400606326288, 1.3694715822118335, 2.4012976570634867, -1.0080863771319573, -1.8877296722875645, 0.7691468308728573, 2.0618154415617327], "goal": [1.2494065927532132, 1.7628, -1.6050597917606033, -2.057642998096644, 1.7254284704431613, 1.4515171605853547, 1.7444433101318058]}
