# cage problem 2 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.44, 0.44, 0.04], "pose": {"position": [0.674313, 0.10777, 0.097508], "rpy": [0.0, 0.0, 6.902479], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.822651, 0.296969, 0.417508], "rpy": [0.0, 0.0, 6.902479], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.863512, -0.040567, 0.417508], "rpy": [0.0, 0.0, 6.902479], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.485115, 0.256108, 0.417508], "rpy": [0.0, 0.0, 6.902479], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.525976, -0.081428, 0.417508], "rpy": [0.0, 0.0, 6.902479], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.38, 0.38, 0.02], "pose": {"position": [0.674313, 0.10777, 0.727508], "rpy": [0.0, 0.0, 6.902479], "degrees": true}}
queries:
  - {"name": "cage_02", "start": [0.5047949467583177, -0.03205202032804349, -0.05075767137491341, -0.8447281462425714, -0.0022390556358588207, 0.8127186287827294, -0.9426946722603665], "goal": [-1.4997830271603987, -1.5458598030305963, 1.3968752428542601, -2.2556142553202925, 2.8838922831560483, 2.389836012452108, -0.3841085932746375]}
