# table_pick problem 14 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.663036, 0.017969, 0.26757], "rpy": [0.0, 0.0, -0.921346], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.03, "length": 0.14, "pose": {"position": [0.639844, 0.090286, 0.35757], "rpy": [0.0, 0.0, -0.921346], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.03, "length": 0.14, "pose": {"position": [0.672991, -0.20646, 0.35757], "rpy": [0.0, 0.0, -0.921346], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.03, "length": 0.14, "pose": {"position": [0.567063, 0.21679, 0.35757], "rpy": [0.0, 0.0, -0.921346], "degrees": true}}
queries:
  - {"name": "table_pick_14", "start": [2.446454231652043, -0.5469614237981081, -1.4551505258100133, -1.0235821982118893, -0.6370506794082396, 1.0522120610631933, -2.3754635501169323], "goal": [-0.08081972711081234, -0.3051532060445342, 0.28997081103860367, -2.554738342167059, -2.809237003391078, 2.4417488139193098, -1.136321601203873]}
