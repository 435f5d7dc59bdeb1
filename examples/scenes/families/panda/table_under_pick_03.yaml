# table_under_pick problem 3 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.85484, 0.073301, 0.616393], "rpy": [0.0, 0.0, 6.247137], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.004684, 0.542392, 0.306393], "rpy": [0.0, 0.0, 6.247137], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.10262, -0.352263, 0.306393], "rpy": [0.0, 0.0, 6.247137], "degrees": true}}
queries:
  - {"name": "table_under_pick_03", "start": [-1.2953248990765336, 0.432040608063838, 1.9928199843974814, -0.7721632396187188, -0.6421928372191051, 0.6915832522953774, -0.09797954296022862], "goal": [-2.5652925563569324, -0.4054536288587511, 2.40395380405892, -2.2412230294894298, 2.887620492436688, 2.0878449450101906, 1.650021323269256]}
