# cage problem 10 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.44, 0.44, 0.04], "pose": {"position": [0.673838, 0.035213, 0.11367], "rpy": [0.0, 0.0, 4.459716], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.830104, 0.217918, 0.43367], "rpy": [0.0, 0.0, 4.459716], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.856542, -0.121053, 0.43367], "rpy": [0.0, 0.0, 4.459716], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.491134, 0.19148, 0.43367], "rpy": [0.0, 0.0, 4.459716], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.517572, -0.147491, 0.43367], "rpy": [0.0, 0.0, 4.459716], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.38, 0.38, 0.02], "pose": {"position": [0.673838, 0.035213, 0.74367], "rpy": [0.0, 0.0, 4.459716], "degrees": true}}
queries:
  - {"name": "cage_10", "start": [-0.08679367075570021, -0.11788328880228807, 0.1567534088604973, -0.9517189087347184, 0.024761109246111086, 0.8354203678509441, -2.4911611345278724], "goal": [1.5273085250803249, 1.7628, -1.814476219175768, -2.3700474465326646, 2.8692701182453697, 2.202343344324477, 1.8518922372755822]}
