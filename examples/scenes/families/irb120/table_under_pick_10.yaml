# table_under_pick problem 10 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.564637, -0.040287, 0.401723], "rpy": [0.0, 0.0, -4.184252], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.722221, 0.254263, 0.19143], "rpy": [0.0, 0.0, -4.184252], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.677675, -0.354636, 0.19143], "rpy": [0.0, 0.0, -4.184252], "degrees": true}}
queries:
  - {"name": "table_under_pick_10", "start": [-0.3289992030870753, -0.05815970901641496, 0.2080443916252009, 2.2981088915762624e-16, 1.4209116441861107, 1.2584323799100439], "goal": [-0.31414071318156533, 0.9722371830710805, 0.3114361003799978, -0.2509849372892494, -1.2922042407098777, -4.260005759072285]}
