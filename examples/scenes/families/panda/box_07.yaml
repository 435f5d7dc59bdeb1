# box problem 7 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.32, 0.32, 0.02], "pose": {"position": [0.522386, 0.063246, 0.015725], "rpy": [0.0, 0.0, 4.108454], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.362797, 0.051783, 0.115725], "rpy": [0.0, 0.0, 4.108454], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.681975, 0.074709, 0.115725], "rpy": [0.0, 0.0, 4.108454], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.510923, 0.222835, 0.115725], "rpy": [0.0, 0.0, 4.108454], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.533849, -0.096343, 0.115725], "rpy": [0.0, 0.0, 4.108454], "degrees": true}}
queries:
  - {"name": "box_07", "start": [0.27881291837552175, 1.2886433684779863, -2.229350700061715, -1.5524640862917964, 1.232081195571557, 0.93628910226853, 0.9118403825073955], "goal": [-1.1701912967629495, 1.7628, 1.5971159697006438, -2.1420976446131488, -1.719049728966975, 1.4455536148342496, -0.5261900355644288]}
