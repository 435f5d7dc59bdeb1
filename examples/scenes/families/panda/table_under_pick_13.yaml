# table_under_pick problem 13 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.823992, -0.105414, 0.580179], "rpy": [0.0, 0.0, -7.694796], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.082445, 0.313755, 0.270179], "rpy": [0.0, 0.0, -7.694796], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.04, 0.04, 0.58], "pose": {"position": [0.961938, -0.578141, 0.270179], "rpy": [0.0, 0.0, -7.694796], "degrees": true}}
queries:
  - {"name": "table_under_pick_13", "start": [-2.224464143593941, 0.23175002193405456, 2.1068895686922535, -0.9813965344720937, -0.2594752174487688, 0.8782172191813863, 0.10439147516450377], "goal": [1.6524067525612973, -0.8637276506252695, -1.9367983925497614, -2.353479936774931, 2.8716692168565934, 2.173832358485248, 0.3186741716905556]}
