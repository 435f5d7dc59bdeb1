# table_pick problem 16 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.638834, -0.0868, 0.273897], "rpy": [0.0, 0.0, -6.84095], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.03, "length": 0.14, "pose": {"position": [0.56397, -0.062904, 0.363897], "rpy": [0.0, 0.0, -6.84095], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.03, "length": 0.14, "pose": {"position": [0.515734, -0.315607, 0.363897], "rpy": [0.0, 0.0, -6.84095], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.03, "length": 0.14, "pose": {"position": [0.699226, 0.151252, 0.363897], "rpy": [0.0, 0.0, -6.84095], "degrees": true}}
queries:
  - {"name": "table_pick_16", "start": [0.5864475557515821, 1.2823821215097997, -2.832980004181649, -1.374901835318, 1.236305499259119, 0.31338135402895756, 0.071363097767899], "goal": [-2.2239307270536703, 1.1833283345681678, 2.0345639718436916, -2.7591684772159994, -2.809602100555848, 2.4286404998665514, -2.061689050391068]}
