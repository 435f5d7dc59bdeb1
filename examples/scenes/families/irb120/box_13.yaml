# box problem 13 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.217076, 0.217076, 0.02], "pose": {"position": [0.353901, 0.031366, 0.020307], "rpy": [0.0, 0.0, 4.74197], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.245734, 0.022394, 0.088143], "rpy": [0.0, 0.0, 4.74197], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.462067, 0.040339, 0.088143], "rpy": [0.0, 0.0, 4.74197], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.344928, 0.139533, 0.088143], "rpy": [0.0, 0.0, 4.74197], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.362873, -0.0768, 0.088143], "rpy": [0.0, 0.0, 4.74197], "degrees": true}}
queries:
  - {"name": "box_13", "start": [-0.8787777584082271, 0.25928319375953357, 0.48269811976358884, -5.950975136500379e-14, 0.8288150132717529, 4.052032304144202], "goal": [0.15128306975355427, 0.9738818798483084, 0.4178031070497416, -1.1668284894847077e-15, 0.1791113398968462, 4.722391878132731]}
