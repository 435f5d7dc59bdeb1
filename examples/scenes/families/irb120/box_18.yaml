# box problem 18 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.217076, 0.217076, 0.02], "pose": {"position": [0.36924, -0.028901, 0.008906], "rpy": [0.0, 0.0, -2.868738], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.260838, -0.023469, 0.076742], "rpy": [0.0, 0.0, -2.868738], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.477642, -0.034333, 0.076742], "rpy": [0.0, 0.0, -2.868738], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.374672, 0.079501, 0.076742], "rpy": [0.0, 0.0, -2.868738], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.363808, -0.137303, 0.076742], "rpy": [0.0, 0.0, -2.868738], "degrees": true}}
queries:
  - {"name": "box_18", "start": [-1.0428480116735628, 0.36819993449697824, 0.2989607303557764, 2.7129554362735787e-16, 0.9036356619421422, 1.0364102670166049], "goal": [-0.09037309253932858, 1.0511877732792154, 0.2703762111690633, -1.659234369764243e-14, 0.24923234234661526, 1.8520857677830131]}
