# table_under_pick problem 9 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.863083, 0.051121, 0.607817], "rpy": [0.0, 0.0, 1.857889], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.048389, 0.507369, 0.297817], "rpy": [0.0, 0.0, 1.857889], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.077567, -0.392158, 0.297817], "rpy": [0.0, 0.0, 1.857889], "degrees": true}}
queries:
  - {"name": "table_under_pick_09", "start": [-0.6936554599456003, 0.06609752601321274, 0.8652548237091761, -0.8039261262889659, -0.06709858744224417, 0.847940764387415, -0.7212970181355544], "goal": [-1.0731571807816513, 0.47218403840514583, 0.9142024642753094, -2.1964058379243814, 2.8346331065487735, 2.2810561326486707, 1.862521647658922]}
