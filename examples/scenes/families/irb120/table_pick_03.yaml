# table_pick problem 3 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.455828, -0.013824, 0.201651], "rpy": [0.0, 0.0, -3.821728], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.475694, -0.021407, 0.262703], "rpy": [0.0, 0.0, -3.821728], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.421903, -0.212112, 0.262703], "rpy": [0.0, 0.0, -3.821728], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.450479, 0.172728, 0.262703], "rpy": [0.0, 0.0, -3.821728], "degrees": true}}
queries:
  - {"name": "table_pick_03", "start": [0.45123956421740896, -0.014017932111432345, 0.35870603694982317, 1.482773427390787e-11, 1.226108221912573, 2.6331956100804272], "goal": [-0.030859292866213032, 0.4682487523818243, 0.5792335690457681, 0.04137459473126465, -1.0478528537571388, 0.5976811131069523]}
