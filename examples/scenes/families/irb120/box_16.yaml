# box problem 16 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.217076, 0.217076, 0.02], "pose": {"position": [0.38557, -0.019494, -0.003801], "rpy": [0.0, 0.0, -4.629621], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.277386, -0.010734, 0.064035], "rpy": [0.0, 0.0, -4.629621], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.493754, -0.028255, 0.064035], "rpy": [0.0, 0.0, -4.629621], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.394331, 0.08869, 0.064035], "rpy": [0.0, 0.0, -4.629621], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.376809, -0.127678, 0.064035], "rpy": [0.0, 0.0, -4.629621], "degrees": true}}
queries:
  - {"name": "box_16", "start": [-0.8267249352816493, 0.5877536159405996, 0.2944175243564605, -1.7584376977552275e-16, 0.6886251864978368, -6.811547282979785], "goal": [-0.04063633242138743, 1.19479425072769, 0.06117740931200945, -1.872450617612111e-10, 0.3148246667307862, 3.4226075696835085]}
