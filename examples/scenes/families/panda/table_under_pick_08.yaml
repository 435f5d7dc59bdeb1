# table_under_pick problem 8 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.84816, 0.052761, 0.591485], "rpy": [0.0, 0.0, 3.885862], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.017204, 0.51528, 0.281485], "rpy": [0.0, 0.0, 3.885862], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.078196, -0.382651, 0.281485], "rpy": [0.0, 0.0, 3.885862], "degrees": true}}
queries:
  - {"name": "table_under_pick_08", "start": [2.777274090946687, -0.4642408471844478, -2.8973, -0.10905349879831086, -0.20185846873539404, 0.5706212352038253, -1.433899719918739], "goal": [1.528298820173597, -1.7628, -1.7084544222386653, -2.1654347125668925, 2.8972803524369897, 2.6434218727884384, -2.760920670512693]}
