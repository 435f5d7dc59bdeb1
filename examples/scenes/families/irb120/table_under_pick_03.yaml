# table_under_pick problem 3 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.579891, 0.049725, 0.418138], "rpy": [0.0, 0.0, 6.247137], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.68154, 0.367939, 0.207846], "rpy": [0.0, 0.0, 6.247137], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.747976, -0.238962, 0.207846], "rpy": [0.0, 0.0, 6.247137], "degrees": true}}
queries:
  - {"name": "table_under_pick_03", "start": [0.5350783861304635, -0.05388949164375614, 0.1875590522579922, -3.9468123540623744e-15, 1.437126766180658, 1.9337120205083265], "goal": [0.2720987738847889, 0.978578293232811, 0.3215156397581584, 0.16911363009686053, -1.3037735058146722, -2.487367778030512]}
