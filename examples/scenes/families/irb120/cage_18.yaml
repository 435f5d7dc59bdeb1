# cage problem 18 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.29848, 0.29848, 0.027135], "pose": {"position": [0.46338, -0.025631, 0.065668], "rpy": [0.0, 0.0, -4.084082], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.586622, 0.081185, 0.282744], "rpy": [0.0, 0.0, -4.084082], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.570195, -0.148873, 0.282744], "rpy": [0.0, 0.0, -4.084082], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.356564, 0.097611, 0.282744], "rpy": [0.0, 0.0, -4.084082], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.340138, -0.132446, 0.282744], "rpy": [0.0, 0.0, -4.084082], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.257778, 0.257778, 0.02], "pose": {"position": [0.46338, -0.025631, 0.493036], "rpy": [0.0, 0.0, -4.084082], "degrees": true}}
queries:
  - {"name": "cage_18", "start": [-0.18396033877204881, -0.16020188323516896, 0.20099962593284434, 1.5038770259944902e-16, 1.5299985840972214, 0.7748336988762602], "goal": [0.003434125708403984, 0.557325024285018, 0.49713202300155585, 0.08586397702697467, -1.0560401668486707, -0.8290342667025217]}
