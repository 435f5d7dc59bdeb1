# table_pick problem 19 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.630064, 0.014899, 0.288856], "rpy": [0.0, 0.0, 0.954603], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.03, "length": 0.14, "pose": {"position": [0.684734, 0.038375, 0.378856], "rpy": [0.0, 0.0, 0.954603], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.03, "length": 0.14, "pose": {"position": [0.653324, -0.147895, 0.378856], "rpy": [0.0, 0.0, 0.954603], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.03, "length": 0.14, "pose": {"position": [0.576978, 0.281539, 0.378856], "rpy": [0.0, 0.0, 0.954603], "degrees": true}}
queries:
  - {"name": "table_pick_19", "start": [-1.4456848926929897, 0.16520991463971776, 1.5658173926054146, -1.1276696512892281, -0.1824287038228006, 1.1349383088083513, 2.261841077390022], "goal": [1.6283272415446728, 1.7628, -1.7765717246383772, -2.451189091650321, 2.8582391193977346, 2.282071341804434, 1.053149017447238]}
