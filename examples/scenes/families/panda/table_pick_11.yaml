# table_pick problem 11 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.616136, -0.080593, 0.299347], "rpy": [0.0, 0.0, -7.579708], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.03, "length": 0.14, "pose": {"position": [0.623924, -0.115169, 0.389347], "rpy": [0.0, 0.0, -7.579708], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.03, "length": 0.14, "pose": {"position": [0.512204, -0.264313, 0.389347], "rpy": [0.0, 0.0, -7.579708], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.03, "length": 0.14, "pose": {"position": [0.555637, 0.216335, 0.389347], "rpy": [0.0, 0.0, -7.579708], "degrees": true}}
queries:
  - {"name": "table_pick_11", "start": [0.9373498656236859, -0.5555136964676275, -0.6376202476022789, -1.64469259889476, -0.34318221272761035, 1.2026639024565144, 2.8018900642112703], "goal": [2.0893420081129466, 0.5712669674259283, -2.301282571971163, -2.5240349794938064, 2.882570094452286, 2.5100531351769155, -2.5723903073024803]}
