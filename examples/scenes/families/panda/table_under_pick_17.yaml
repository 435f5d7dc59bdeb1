# table_under_pick problem 17 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.870655, 0.057806, 0.60262], "rpy": [0.0, 0.0, 3.676779], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.041386, 0.519705, 0.29262], "rpy": [0.0, 0.0, 3.676779], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.099101, -0.378443, 0.29262], "rpy": [0.0, 0.0, 3.676779], "degrees": true}}
queries:
  - {"name": "table_under_pick_17", "start": [0.07311817358718017, 0.47175467713505514, -1.9681614222562662, -0.11071592939455509, 1.7510662043907612, 0.440004221824962, -1.722594902591524], "goal": [-1.6382899923256553, -0.7879880886725995, 1.8797789935608442, -2.192303362335134, -2.8208695710590908, 2.398671415598735, -1.4010509795128776]}
