# box problem 1 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.217076, 0.217076, 0.02], "pose": {"position": [0.364217, 0.065873, 0.009295], "rpy": [0.0, 0.0, 7.971865], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.256728, 0.050821, 0.077131], "rpy": [0.0, 0.0, 7.971865], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.471706, 0.080926, 0.077131], "rpy": [0.0, 0.0, 7.971865], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.349164, 0.173362, 0.077131], "rpy": [0.0, 0.0, 7.971865], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.37927, -0.041616, 0.077131], "rpy": [0.0, 0.0, 7.971865], "degrees": true}}
queries:
  - {"name": "box_01", "start": [-0.6588538805197862, 0.5456145635484372, 0.2838617250015059, 7.628080173504475e-13, 0.7413200382449411, -5.623553229804763], "goal": [0.15780470412472464, 1.099602356100229, 0.19011128561604085, 1.2423391497741038e-12, 0.28108268507861145, -2.570090360654935]}
