# box problem 10 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.217076, 0.217076, 0.02], "pose": {"position": [0.385354, -0.010361, 0.006512], "rpy": [0.0, 0.0, 0.611214], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.276822, -0.011518, 0.074349], "rpy": [0.0, 0.0, 0.611214], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.493885, -0.009203, 0.074349], "rpy": [0.0, 0.0, 0.611214], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.384196, 0.098171, 0.074349], "rpy": [0.0, 0.0, 0.611214], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.386511, -0.118892, 0.074349], "rpy": [0.0, 0.0, 0.611214], "degrees": true}}
queries:
  - {"name": "box_10", "start": [-0.9778094748899856, 0.5985239260037583, -0.043956226476853655, -2.292583246243756e-16, 1.016228627267992, -2.323200437496119], "goal": [0.029714688249577383, 1.156737917950888, 0.07975348300200524, -4.669584442988836e-16, 0.33430492584200333, 5.241266565710236]}
