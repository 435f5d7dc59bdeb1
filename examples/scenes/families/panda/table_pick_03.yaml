# table_pick problem 3 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.671953, -0.020379, 0.297261], "rpy": [0.0, 0.0, -3.821728], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.03, "length": 0.14, "pose": {"position": [0.701239, -0.031557, 0.387261], "rpy": [0.0, 0.0, -3.821728], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.03, "length": 0.14, "pose": {"position": [0.621943, -0.312682, 0.387261], "rpy": [0.0, 0.0, -3.821728], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.03, "length": 0.14, "pose": {"position": [0.664068, 0.254626, 0.387261], "rpy": [0.0, 0.0, -3.821728], "degrees": true}}
queries:
  - {"name": "table_pick_03", "start": [-1.4087969853404014, 0.329926619842072, 2.19544112902409, -1.3317216398923515, -0.29199220101063633, 1.1504179266110017, 0.5168658553036622], "goal": [-1.8801027852238292, 0.6466093441549771, 1.9251872338647509, -2.355021736771256, -2.880412851312994, 2.4878722850078994, -1.589003165470885]}
