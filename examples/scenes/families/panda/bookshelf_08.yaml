# bookshelf problem 8 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.743886, 0.024399, 0.156585], "rpy": [0.0, 0.0, 1.537319], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.743886, 0.024399, 0.456585], "rpy": [0.0, 0.0, 1.537319], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.743886, 0.024399, 0.756585], "rpy": [0.0, 0.0, 1.537319], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.743886, 0.024399, 1.056585], "rpy": [0.0, 0.0, 1.537319], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.732887, 0.434252, 0.606585], "rpy": [0.0, 0.0, 1.537319], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.754886, -0.385453, 0.606585], "rpy": [0.0, 0.0, 1.537319], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.8, 0.92], "pose": {"position": [0.903829, 0.028692, 0.606585], "rpy": [0.0, 0.0, 1.537319], "degrees": true}}
queries:
  - {"name": "bookshelf_08", "start": [-0.7430989887400563, 0.6623934490592223, 1.3047127959807607, -2.2288526248338214, -2.738290695329994, 1.9596052164935969, 0.5689074924690023], "goal": [0.6278592977883366, 0.13699148544086018, -1.014942715791605, -1.2100375946885387, 1.0703676157961857, 2.6737890159462117, 2.480901662645578]}
