# box problem 15 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.32, 0.32, 0.02], "pose": {"position": [0.523184, 0.050216, -0.009141], "rpy": [0.0, 0.0, 5.098096], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.363817, 0.035998, 0.090859], "rpy": [0.0, 0.0, 5.098096], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.682551, 0.064434, 0.090859], "rpy": [0.0, 0.0, 5.098096], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.508966, 0.209583, 0.090859], "rpy": [0.0, 0.0, 5.098096], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.537402, -0.109151, 0.090859], "rpy": [0.0, 0.0, 5.098096], "degrees": true}}
queries:
  - {"name": "box_15", "start": [1.9499395042261627, -0.030599102299386415, -2.8951747265886176, -1.9005189350660205, -0.007972337600024257, 1.9301838007048855, -1.0426336373785567], "goal": [1.3889700714715032, 1.7628, -1.573537845197789, -2.1046440267661364, 1.7352520709734534, 1.4712133740484252, 0.18708857848957536]}
