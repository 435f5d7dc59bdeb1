# table_pick problem 2 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.650143, 0.028449, 0.288203], "rpy": [0.0, 0.0, 2.516146], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.03, "length": 0.14, "pose": {"position": [0.65648, 0.017084, 0.378203], "rpy": [0.0, 0.0, 2.516146], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.03, "length": 0.14, "pose": {"position": [0.683154, -0.252947, 0.378203], "rpy": [0.0, 0.0, 2.516146], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.03, "length": 0.14, "pose": {"position": [0.654611, 0.210235, 0.378203], "rpy": [0.0, 0.0, 2.516146], "degrees": true}}
queries:
  - {"name": "table_pick_02", "start": [-2.1970959438063744, -0.3655576888189032, 1.7877236045913072, -0.8445211522535373, 0.4359669297130149, 0.973164673838364, 1.526784008874509], "goal": [-1.5135471119290533, -1.7628, 1.3156876386656176, -2.553238195259317, 2.8321969171447163, 2.1501879108450757, 0.7398713488203902]}
