# table_under_pick problem 14 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.567851, -0.000111, 0.41682], "rpy": [0.0, 0.0, 2.005257], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.692759, 0.309713, 0.206528], "rpy": [0.0, 0.0, 2.005257], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.714122, -0.30044, 0.206528], "rpy": [0.0, 0.0, 2.005257], "degrees": true}}
queries:
  - {"name": "table_under_pick_14", "start": [0.12787404917780315, -0.047334201586129776, 0.15970992071594636, -1.8461062555818648e-16, 1.4584206076650799, 4.133025081247438], "goal": [-0.01747750316972811, 0.8735434879969437, 0.37605096310172736, -0.05529866424042873, -1.250052424069481, 0.4772049130999718]}
