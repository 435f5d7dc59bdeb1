# table_under_pick problem 16 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.832668, 0.081091, 0.59987], "rpy": [0.0, 0.0, 4.393673], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.04, 0.04, 0.58], "pose": {"position": [0.997606, 0.54509, 0.28987], "rpy": [0.0, 0.0, 4.393673], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.066554, -0.352265, 0.28987], "rpy": [0.0, 0.0, 4.393673], "degrees": true}}
queries:
  - {"name": "table_under_pick_16", "start": [0.6475397324446824, -0.13382039471100246, -0.34833503127546683, -1.0320020503000251, -0.05785315601878869, 0.9069440844402105, 2.154723248122002], "goal": [-1.636440108174476, -0.6381374219008743, 2.122308041769045, -2.2274681900079423, -2.5429343558501323, 2.2962477504528978, -2.0675952728318228]}
