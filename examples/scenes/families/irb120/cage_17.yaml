# cage problem 17 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.29848, 0.29848, 0.027135], "pose": {"position": [0.462466, 0.071684, 0.07656], "rpy": [0.0, 0.0, 6.580792], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.563811, 0.199462, 0.293636], "rpy": [0.0, 0.0, 6.580792], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.590244, -0.029662, 0.293636], "rpy": [0.0, 0.0, 6.580792], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.334687, 0.173029, 0.293636], "rpy": [0.0, 0.0, 6.580792], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.36112, -0.056094, 0.293636], "rpy": [0.0, 0.0, 6.580792], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.257778, 0.257778, 0.02], "pose": {"position": [0.462466, 0.071684, 0.503928], "rpy": [0.0, 0.0, 6.580792], "degrees": true}}
queries:
  - {"name": "cage_17", "start": [0.15931660914521933, -0.13517540418158652, 0.2325257746160623, 1.8963592825991603e-17, 1.4734459563604205, -3.215978351136675], "goal": [0.15008959150786205, 0.4554980224491607, 0.5620279416166749, 0.04140467717544023, -1.0179092231039275, 6.414186890585455]}
