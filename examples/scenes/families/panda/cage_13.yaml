# cage problem 13 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.44, 0.44, 0.04], "pose": {"position": [0.681467, -0.055582, 0.109889], "rpy": [0.0, 0.0, -5.791702], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.867754, 0.096395, 0.429889], "rpy": [0.0, 0.0, -5.791702], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.833444, -0.24187, 0.429889], "rpy": [0.0, 0.0, -5.791702], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.52949, 0.130705, 0.429889], "rpy": [0.0, 0.0, -5.791702], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.49518, -0.20756, 0.429889], "rpy": [0.0, 0.0, -5.791702], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.38, 0.38, 0.02], "pose": {"position": [0.681467, -0.055582, 0.739889], "rpy": [0.0, 0.0, -5.791702], "degrees": true}}
queries:
  - {"name": "cage_13", "start": [2.527176137327523, -0.8363556199723624, -0.3397211763024844, -0.7802781158604074, -1.6751394357099667, 0.2513103869473999, -0.19510557440667572], "goal": [1.382715979610664, -0.8106556340483453, -1.2821194068399078, -2.3247018246367097, -2.7914464946732704, 2.421492257138548, -2.593781647941988]}
