# box problem 15 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.217076, 0.217076, 0.02], "pose": {"position": [0.354909, 0.034065, -0.006201], "rpy": [0.0, 0.0, 5.098096], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.2468, 0.02442, 0.061635], "rpy": [0.0, 0.0, 5.098096], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.463017, 0.04371, 0.061635], "rpy": [0.0, 0.0, 5.098096], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.345264, 0.142173, 0.061635], "rpy": [0.0, 0.0, 5.098096], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.364553, -0.074044, 0.061635], "rpy": [0.0, 0.0, 5.098096], "degrees": true}}
queries:
  - {"name": "box_15", "start": [-0.9482680125545577, 0.5521332723744143, 0.3408210712274142, 2.6032820615935136e-16, 0.6778419831930681, 1.307834874256169], "goal": [0.03593840720364254, 1.0441033767647123, 0.33174536884305406, -6.562009297755595e-12, 0.19494758118674205, 2.2415820339325325]}
