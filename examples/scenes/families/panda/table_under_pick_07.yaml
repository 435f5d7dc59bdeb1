# table_under_pick problem 7 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.85065, 0.017298, 0.58247], "rpy": [0.0, 0.0, -0.487847], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.054474, 0.465579, 0.27247], "rpy": [0.0, 0.0, -0.487847], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.046811, -0.434388, 0.27247], "rpy": [0.0, 0.0, -0.487847], "degrees": true}}
queries:
  - {"name": "table_under_pick_07", "start": [0.6811863074266113, 0.27783797107367847, -0.9419206450163914, -0.4664929707039601, 0.36722235484648613, 0.6659410714384882, -0.8085040799464203], "goal": [1.5395202765586424, -1.256824496841117, -1.7763609565215854, -2.241933934006174, 2.7986370933063385, 2.463493424423456, 1.5492525965962012]}
