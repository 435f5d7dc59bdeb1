# cage problem 4 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.44, 0.44, 0.04], "pose": {"position": [0.709578, -0.033488, 0.085353], "rpy": [0.0, 0.0, -1.083023], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.88276, 0.133268, 0.405353], "rpy": [0.0, 0.0, -1.083023], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.876334, -0.206671, 0.405353], "rpy": [0.0, 0.0, -1.083023], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.542821, 0.139695, 0.405353], "rpy": [0.0, 0.0, -1.083023], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.536395, -0.200245, 0.405353], "rpy": [0.0, 0.0, -1.083023], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.38, 0.38, 0.02], "pose": {"position": [0.709578, -0.033488, 0.715353], "rpy": [0.0, 0.0, -1.083023], "degrees": true}}
queries:
  - {"name": "cage_04", "start": [0.39735631828388057, 0.2699667388822772, -1.3694367518953847, -0.690719041705179, 0.3795307387220508, 0.7828769017605229, -2.177765207286574], "goal": [1.4955001449506258, 1.070806673706854, -1.7241215598427584, -2.3287107535357516, 2.8948295672627316, 2.3180280840992347, -1.0192035153228833]}
