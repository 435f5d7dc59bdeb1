# table_under_pick problem 2 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.832526, 0.112694, 0.585003], "rpy": [0.0, 0.0, 6.107257], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.04, 0.04, 0.58], "pose": {"position": [0.983516, 0.581418, 0.275003], "rpy": [0.0, 0.0, 6.107257], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.079267, -0.313474, 0.275003], "rpy": [0.0, 0.0, 6.107257], "degrees": true}}
queries:
  - {"name": "table_under_pick_02", "start": [1.82595094667226, -0.6434985387332277, -0.8067615618731936, -1.0783768991628504, -0.7054342204503526, 0.7317694513737388, -2.087744125568833], "goal": [1.7185080107795734, -1.3725709686987024, -1.8368305735666561, -2.112113112849121, 2.6950755834034283, 2.5102567030611334, -0.48361429816834867]}
