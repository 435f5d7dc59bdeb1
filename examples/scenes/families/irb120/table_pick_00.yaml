# table_pick problem 0 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.450081, 0.014904, 0.201747], "rpy": [0.0, 0.0, 1.706172], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.456442, -0.009905, 0.2628], "rpy": [0.0, 0.0, 1.706172], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.390078, -0.090365, 0.2628], "rpy": [0.0, 0.0, 1.706172], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.470226, 0.210222, 0.2628], "rpy": [0.0, 0.0, 1.706172], "degrees": true}}
queries:
  - {"name": "table_pick_00", "start": [-0.40760474484448, 0.3207852299335847, -0.14887392717216813, -2.350721007973756e-16, 1.39888502403348, -1.7673766783469091], "goal": [-0.025431395335255378, 0.48644586946855023, 0.6391148251966827, -0.06115944347620142, -1.1262876522154535, 3.0360669403510805]}
