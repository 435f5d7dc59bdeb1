# table_pick problem 7 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.434143, 0.018415, 0.200243], "rpy": [0.0, 0.0, 0.969299], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.381026, 0.031444, 0.261296], "rpy": [0.0, 0.0, 0.969299], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.463075, -0.102964, 0.261296], "rpy": [0.0, 0.0, 0.969299], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.447074, 0.181374, 0.261296], "rpy": [0.0, 0.0, 0.969299], "degrees": true}}
queries:
  - {"name": "table_pick_07", "start": [-0.469754921074349, -0.11859268702684898, 0.47504038575124585, 9.950689450767712e-17, 1.2143486280704994, -3.4507355643053534], "goal": [0.14708752089610733, 0.2543551812405864, 0.9504274498320205, 0.13928886679605168, -1.2080232721711877, 1.3570569077489951]}
