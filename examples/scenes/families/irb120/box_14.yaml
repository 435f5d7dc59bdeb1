# box problem 14 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.217076, 0.217076, 0.02], "pose": {"position": [0.377486, 0.028482, 0.011617], "rpy": [0.0, 0.0, 3.304004], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.269129, 0.022227, 0.079453], "rpy": [0.0, 0.0, 3.304004], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.485844, 0.034738, 0.079453], "rpy": [0.0, 0.0, 3.304004], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.371231, 0.13684, 0.079453], "rpy": [0.0, 0.0, 3.304004], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.383742, -0.079875, 0.079453], "rpy": [0.0, 0.0, 3.304004], "degrees": true}}
queries:
  - {"name": "box_14", "start": [-0.9228456373179972, 0.40471887009368107, 0.24140559275483642, -1.8925193718910907e-13, 0.9246718639463514, -0.6091443791146904], "goal": [0.04841724194107099, 1.0215424119033576, 0.34624403731633857, 2.5707228595636096e-15, 0.20300987757520064, -5.500073203735448]}
