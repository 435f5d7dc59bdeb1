# table_under_pick problem 18 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.565769, -0.060228, 0.398636], "rpy": [0.0, 0.0, -7.873925], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.741982, 0.223571, 0.188343], "rpy": [0.0, 0.0, -7.873925], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.658343, -0.381199, 0.188343], "rpy": [0.0, 0.0, -7.873925], "degrees": true}}
queries:
  - {"name": "table_under_pick_18", "start": [-0.4599300874994693, -0.07602359676299522, 0.16611913484144342, -1.4614275071692914e-12, 1.480700788717706, -2.7756066010053364], "goal": [-0.41128525931960397, 1.0470880143778414, 0.29088332270599765, -0.2810646024923648, -1.3467988463860798, -0.7800580830363247]}
