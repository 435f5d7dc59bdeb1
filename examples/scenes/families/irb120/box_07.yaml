# box problem 7 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.217076, 0.217076, 0.02], "pose": {"position": [0.354367, 0.042904, 0.010667], "rpy": [0.0, 0.0, 4.108454], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.246108, 0.035127, 0.078503], "rpy": [0.0, 0.0, 4.108454], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.462626, 0.05068, 0.078503], "rpy": [0.0, 0.0, 4.108454], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.346591, 0.151163, 0.078503], "rpy": [0.0, 0.0, 4.108454], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.362143, -0.065355, 0.078503], "rpy": [0.0, 0.0, 4.108454], "degrees": true}}
queries:
  - {"name": "box_07", "start": [-0.7180632111518633, 0.32021432536616645, 0.33721950454618044, 1.2012494824528824e-12, 0.9133624968827464, -2.2504041970632196], "goal": [0.15758231079025356, 1.0634310156471423, 0.30018070547289005, 1.8081064824116268e-14, 0.20718460567484745, 1.0275280678024774]}
