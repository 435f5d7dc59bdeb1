# box problem 17 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.217076, 0.217076, 0.02], "pose": {"position": [0.353473, 0.035899, -0.004368], "rpy": [0.0, 0.0, 4.530372], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.245274, 0.027326, 0.063468], "rpy": [0.0, 0.0, 4.530372], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.461672, 0.044472, 0.063468], "rpy": [0.0, 0.0, 4.530372], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.3449, 0.144098, 0.063468], "rpy": [0.0, 0.0, 4.530372], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.362046, -0.0723, 0.063468], "rpy": [0.0, 0.0, 4.530372], "degrees": true}}
queries:
  - {"name": "box_17", "start": [-0.8462511109985886, 0.2045445378263676, 0.5760950451922398, -7.661189415825695e-17, 0.790156743776289, 3.2383232601487792], "goal": [0.053296532331832305, 1.0840079870698787, 0.33507301159052644, -6.198105225669321e-16, 0.1517153281344909, -4.124572647705083]}
