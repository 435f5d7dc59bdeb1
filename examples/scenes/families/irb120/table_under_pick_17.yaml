# table_under_pick problem 17 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.59062, 0.039213, 0.408795], "rpy": [0.0, 0.0, 3.676779], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.706437, 0.352548, 0.198503], "rpy": [0.0, 0.0, 3.676779], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.745589, -0.256721, 0.198503], "rpy": [0.0, 0.0, 3.676779], "degrees": true}}
queries:
  - {"name": "table_under_pick_17", "start": [-0.34875612056520033, -0.05202578506534158, 0.17920008578588267, 5.252106268210905e-18, 1.4436220260743557, 0.06947536167133843], "goal": [-0.17075933973769855, 1.037832701882159, 0.18569791667778393, -0.24925233073258582, -1.2334551292266893, 1.4459052328068889]}
