# cage problem 16 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.44, 0.44, 0.04], "pose": {"position": [0.718346, -0.04167, 0.112133], "rpy": [0.0, 0.0, -4.139186], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.900173, 0.115616, 0.432133], "rpy": [0.0, 0.0, -4.139186], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.875632, -0.223497, 0.432133], "rpy": [0.0, 0.0, -4.139186], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.56106, 0.140157, 0.432133], "rpy": [0.0, 0.0, -4.139186], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.536519, -0.198956, 0.432133], "rpy": [0.0, 0.0, -4.139186], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.38, 0.38, 0.02], "pose": {"position": [0.718346, -0.04167, 0.742133], "rpy": [0.0, 0.0, -4.139186], "degrees": true}}
queries:
  - {"name": "cage_16", "start": [-0.6774003363730785, 0.3075009876065961, 1.4807589467085267, -0.5643162496576816, -0.5149266680254919, 0.6587397750352141, 0.9848815499180519], "goal": [1.496070539729107, -0.2970165631029029, -1.4240348386361317, -2.1484065051769443, -2.8810646890344147, 2.5489168597496286, 2.8973]}
