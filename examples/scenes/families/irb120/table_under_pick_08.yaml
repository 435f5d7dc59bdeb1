# table_under_pick problem 8 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.57536, 0.035791, 0.401241], "rpy": [0.0, 0.0, 3.885862], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.690033, 0.349547, 0.190949], "rpy": [0.0, 0.0, 3.885862], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.731408, -0.259576, 0.190949], "rpy": [0.0, 0.0, 3.885862], "degrees": true}}
queries:
  - {"name": "table_under_pick_08", "start": [-0.33141477802210434, -0.0387870086639975, 0.22923038366610476, 1.603613911660838e-16, 1.3803529517927895, 0.906444110005475], "goal": [-0.12500782981247321, 1.0425724383215784, 0.2534454662441249, -0.20014924027156142, -1.3012389833224256, 3.923516370377174]}
