# cage problem 10 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.29848, 0.29848, 0.027135], "pose": {"position": [0.457106, 0.023887, 0.077109], "rpy": [0.0, 0.0, 4.459716], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.563112, 0.147827, 0.294186], "rpy": [0.0, 0.0, 4.459716], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.581046, -0.082118, 0.294186], "rpy": [0.0, 0.0, 4.459716], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.333167, 0.129893, 0.294186], "rpy": [0.0, 0.0, 4.459716], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.351101, -0.100052, 0.294186], "rpy": [0.0, 0.0, 4.459716], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.257778, 0.257778, 0.02], "pose": {"position": [0.457106, 0.023887, 0.504478], "rpy": [0.0, 0.0, 4.459716], "degrees": true}}
queries:
  - {"name": "cage_10", "start": [0.105428188458451, -0.22999661806787774, 0.33520792971884356, 3.6515624270538e-16, 1.4655850151439311, -0.11504110173974516], "goal": [0.00046578193264298695, 0.5408081328578603, 0.6371885105101972, -0.08372055931201527, -1.1792358554409141, 2.3983235880695335]}
