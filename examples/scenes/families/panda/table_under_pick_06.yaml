# table_under_pick problem 6 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.833149, -0.079343, 0.591109], "rpy": [0.0, 0.0, -4.825784], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.070297, 0.352236, 0.281109], "rpy": [0.0, 0.0, -4.825784], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.04, 0.04, 0.58], "pose": {"position": [0.994583, -0.544573, 0.281109], "rpy": [0.0, 0.0, -4.825784], "degrees": true}}
queries:
  - {"name": "table_under_pick_06", "start": [0.23503763383794601, 0.9197522073021661, -2.8657132025822007, -0.8760420482843367, 1.6831153077291645, 0.21981549976100417, 2.5333286514875355], "goal": [1.6527002112812457, -1.7628, -1.7627341599298116, -2.2401800505671288, 2.847823988161617, 2.283338247381233, -1.9943717056557746]}
