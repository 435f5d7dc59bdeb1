# cage problem 15 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.44, 0.44, 0.04], "pose": {"position": [0.729762, -0.015597, 0.099484], "rpy": [0.0, 0.0, 0.766878], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.897471, 0.156663, 0.419484], "rpy": [0.0, 0.0, 0.766878], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.902022, -0.183307, 0.419484], "rpy": [0.0, 0.0, 0.766878], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.557501, 0.152112, 0.419484], "rpy": [0.0, 0.0, 0.766878], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.562052, -0.187857, 0.419484], "rpy": [0.0, 0.0, 0.766878], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.38, 0.38, 0.02], "pose": {"position": [0.729762, -0.015597, 0.729484], "rpy": [0.0, 0.0, 0.766878], "degrees": true}}
queries:
  - {"name": "cage_15", "start": [-2.2451806383264605, -0.6566520409526796, 0.8671527913361435, -0.789777678008154, 1.0222710930561456, 0.5769911537526854, 1.188032094942295], "goal": [1.7121910640269122, -1.7628, -1.3894119462449797, -2.1004725870839738, -2.8901679505848477, 2.4692181697598987, -2.2074883866924844]}
