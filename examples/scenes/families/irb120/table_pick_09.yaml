# table_pick problem 9 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.428533, 0.063895, 0.195444], "rpy": [0.0, 0.0, 7.297149], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.463512, 0.036049, 0.256497], "rpy": [0.0, 0.0, 7.297149], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.457203, -0.070069, 0.256497], "rpy": [0.0, 0.0, 7.297149], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.395024, 0.205308, 0.256497], "rpy": [0.0, 0.0, 7.297149], "degrees": true}}
queries:
  - {"name": "table_pick_09", "start": [0.7231531185833527, 0.041572838179801196, 0.421745550782798, -4.1634784898253585e-13, 1.107477937832409, 6.940449672721378], "goal": [0.044681520125561154, 0.4864879541878257, 0.6141563939264846, -0.0926856791590783, -1.1023793774002666, 6.7853666475981935]}
