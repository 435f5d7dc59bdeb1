# cage problem 2 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.29848, 0.29848, 0.027135], "pose": {"position": [0.457429, 0.073107, 0.066146], "rpy": [0.0, 0.0, 6.902479], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.558055, 0.201452, 0.283222], "rpy": [0.0, 0.0, 6.902479], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.585774, -0.027519, 0.283222], "rpy": [0.0, 0.0, 6.902479], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.329084, 0.173734, 0.283222], "rpy": [0.0, 0.0, 6.902479], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.356803, -0.055238, 0.283222], "rpy": [0.0, 0.0, 6.902479], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.257778, 0.257778, 0.02], "pose": {"position": [0.457429, 0.073107, 0.493514], "rpy": [0.0, 0.0, 6.902479], "degrees": true}}
queries:
  - {"name": "cage_02", "start": [-0.23689273970769162, -0.08650819665108611, 0.13390287607339635, 2.4223885969558644e-16, 1.5234016473725864, -4.8914631297103135], "goal": [0.09660140893093441, 0.5889166922971831, 0.5092440359207853, -0.026807232976215144, -1.098306370266435, -6.574372573651895]}
