# table_under_pick problem 9 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.585483, 0.034679, 0.412321], "rpy": [0.0, 0.0, 1.857889], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.711188, 0.34418, 0.202028], "rpy": [0.0, 0.0, 1.857889], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.730981, -0.266025, 0.202028], "rpy": [0.0, 0.0, 1.857889], "degrees": true}}
queries:
  - {"name": "table_under_pick_09", "start": [0.5043348391492729, -0.05238933709842707, 0.1625283421923659, -1.3591967127675334e-18, 1.4606573217009577, -0.8344266307693036], "goal": [0.38273301072872234, 0.9958563234076395, 0.20409348679140335, 0.3736131214845504, -1.2234595906665005, 4.001402586478535]}
