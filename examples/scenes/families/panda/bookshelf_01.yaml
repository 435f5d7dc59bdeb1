# bookshelf problem 1 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.767109, 0.047785, 0.139521], "rpy": [0.0, 0.0, 5.310619], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.767109, 0.047785, 0.439521], "rpy": [0.0, 0.0, 5.310619], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.767109, 0.047785, 0.739521], "rpy": [0.0, 0.0, 5.310619], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.767109, 0.047785, 1.039521], "rpy": [0.0, 0.0, 5.310619], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.729161, 0.456025, 0.589521], "rpy": [0.0, 0.0, 5.310619], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.805056, -0.360455, 0.589521], "rpy": [0.0, 0.0, 5.310619], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.8, 0.92], "pose": {"position": [0.926422, 0.062594, 0.589521], "rpy": [0.0, 0.0, 5.310619], "degrees": true}}
queries:
  - {"name": "bookshelf_01", "start": [1.416178195573287, 0.534451042735517, -1.1482472969565767, -2.098562756200468, -2.8098784591604375, 2.458799849847364, -2.4741250751259387], "goal": [-1.2585060139023434, -0.48319475686277064, 1.4916774445402627, -2.111485025231625, 0.2664855189979389, 3.5941898169167557, 0.12543869944877695]}
