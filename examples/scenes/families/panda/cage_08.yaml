# cage problem 8 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.44, 0.44, 0.04], "pose": {"position": [0.708841, 0.067175, 0.116755], "rpy": [0.0, 0.0, 3.165103], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.869195, 0.246302, 0.436755], "rpy": [0.0, 0.0, 3.165103], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.887967, -0.093179, 0.436755], "rpy": [0.0, 0.0, 3.165103], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.529714, 0.22753, 0.436755], "rpy": [0.0, 0.0, 3.165103], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.548486, -0.111952, 0.436755], "rpy": [0.0, 0.0, 3.165103], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.38, 0.38, 0.02], "pose": {"position": [0.708841, 0.067175, 0.746755], "rpy": [0.0, 0.0, 3.165103], "degrees": true}}
queries:
  - {"name": "cage_08", "start": [2.0352882502423277, -0.43234008838066307, -1.045682213777325, -0.7955717231077822, -0.6259095655116212, 0.6672781640217172, 2.022103816550967], "goal": [-1.477049867610804, -0.9965810916165205, 1.4045007668305955, -2.1576413330846664, 2.870381197352021, 2.570619954443551, 2.348912228845626]}
