# cage problem 6 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.44, 0.44, 0.04], "pose": {"position": [0.691567, -0.041175, 0.10517], "rpy": [0.0, 0.0, -3.728644], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.872263, 0.117409, 0.42517], "rpy": [0.0, 0.0, -3.728644], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.850152, -0.221871, 0.42517], "rpy": [0.0, 0.0, -3.728644], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.532983, 0.13952, 0.42517], "rpy": [0.0, 0.0, -3.728644], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.510872, -0.19976, 0.42517], "rpy": [0.0, 0.0, -3.728644], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.38, 0.38, 0.02], "pose": {"position": [0.691567, -0.041175, 0.73517], "rpy": [0.0, 0.0, -3.728644], "degrees": true}}
queries:
  - {"name": "cage_06", "start": [2.463496409025176, -0.23849832409274097, -2.2507091482366945, -0.4716488016583705, -0.3098457356715123, 0.6466310669546977, -1.34255794589303], "goal": [1.5171804928837438, -1.7628, -1.3206782718920984, -2.3828773202195443, -2.809366061992922, 2.289946679803112, -0.6904771873241277]}
