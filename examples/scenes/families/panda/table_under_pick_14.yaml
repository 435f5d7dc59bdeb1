# table_under_pick problem 14 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.837091, -0.000163, 0.614451], "rpy": [0.0, 0.0, 2.005257], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.021222, 0.456559, 0.304451], "rpy": [0.0, 0.0, 2.005257], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.052714, -0.44289, 0.304451], "rpy": [0.0, 0.0, 2.005257], "degrees": true}}
queries:
  - {"name": "table_under_pick_14", "start": [1.731233856767384, -0.3142573533720715, -1.5068503484869624, -0.6501128007275531, -0.5035669917755936, 0.6935404182690643, -1.117627865773592], "goal": [-1.5335227147059078, 0.9996132704873193, 1.3509200424514396, -2.2805953520637083, 2.8136880534027355, 2.402657148952811, -0.7572188616406115]}
