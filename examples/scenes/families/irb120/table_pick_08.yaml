# table_pick problem 8 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.448612, 0.036326, 0.189802], "rpy": [0.0, 0.0, 3.457878], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.396482, 0.028361, 0.250854], "rpy": [0.0, 0.0, 3.457878], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.441204, -0.157426, 0.250854], "rpy": [0.0, 0.0, 3.457878], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.439323, 0.227036, 0.250854], "rpy": [0.0, 0.0, 3.457878], "degrees": true}}
queries:
  - {"name": "table_pick_08", "start": [0.6766272176387526, -0.013630668478848538, 0.23887465233558233, 1.747353221121027e-16, 1.3455523429381626, -4.356760498068878], "goal": [0.08904907830238137, 0.3730483998741839, 0.9004257389409669, 0.03001386147499456, -1.2736002989253155, 0.9413010260572898]}
