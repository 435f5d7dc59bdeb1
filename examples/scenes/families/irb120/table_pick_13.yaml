# table_pick problem 13 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.433545, 0.021739, 0.198605], "rpy": [0.0, 0.0, 1.36631], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.380721, 0.017596, 0.259658], "rpy": [0.0, 0.0, 1.36631], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.393307, -0.118625, 0.259658], "rpy": [0.0, 0.0, 1.36631], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.476612, 0.171163, 0.259658], "rpy": [0.0, 0.0, 1.36631], "degrees": true}}
queries:
  - {"name": "table_pick_13", "start": [-0.021780366197845596, 0.047060905828007385, 0.3474619651666584, 2.700475442770082e-15, 1.1762734558002303, 1.6426413562207034], "goal": [0.05449160149179245, 0.24778872815474118, 0.9272002017729036, 0.033211015584826836, -1.1751851159827689, -2.0399417910995292]}
