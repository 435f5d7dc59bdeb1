# bookshelf problem 18 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.504386, 0.032892, 0.11204], "rpy": [0.0, 0.0, 4.47501], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.504386, 0.032892, 0.315549], "rpy": [0.0, 0.0, 4.47501], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.504386, 0.032892, 0.519058], "rpy": [0.0, 0.0, 4.47501], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.504386, 0.032892, 0.722567], "rpy": [0.0, 0.0, 4.47501], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.482686, 0.310173, 0.417303], "rpy": [0.0, 0.0, 4.47501], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.526087, -0.244389, 0.417303], "rpy": [0.0, 0.0, 4.47501], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.54269, 0.624094], "pose": {"position": [0.612593, 0.04136, 0.417303], "rpy": [0.0, 0.0, 4.47501], "degrees": true}}
queries:
  - {"name": "bookshelf_18", "start": [-0.18883193609966464, 0.32238114243792776, -0.34710374458156745, -1.6609481434652085, -0.2680508008961065, -5.541056029552622], "goal": [0.49569920806311907, 0.944988055268952, 0.22268486855904054, -2.692158525792316, 1.2040476354050988, 0.5258463694464361]}
