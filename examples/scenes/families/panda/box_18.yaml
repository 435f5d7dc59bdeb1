# box problem 18 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.32, 0.32, 0.02], "pose": {"position": [0.544311, -0.042605, 0.013129], "rpy": [0.0, 0.0, -2.868738], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.384511, -0.034597, 0.113129], "rpy": [0.0, 0.0, -2.868738], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.70411, -0.050612, 0.113129], "rpy": [0.0, 0.0, -2.868738], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.552319, 0.117195, 0.113129], "rpy": [0.0, 0.0, -2.868738], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.536303, -0.202404, 0.113129], "rpy": [0.0, 0.0, -2.868738], "degrees": true}}
queries:
  - {"name": "box_18", "start": [0.9774397875421096, -1.0778726206083875, -1.1071198175184096, -1.5481423986319154, -1.038445526039207, 1.1542386566658065, -0.6591837765842231], "goal": [1.1374756221756452, 1.477277063331772, -1.4835386576322023, -1.9894315113772958, 1.5203802341486905, 1.688301481789994, 0.6608212543517169]}
