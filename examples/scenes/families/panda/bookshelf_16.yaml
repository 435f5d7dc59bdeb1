# bookshelf problem 16 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.740874, -0.113065, 0.165003], "rpy": [0.0, 0.0, -7.651859], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.740874, -0.113065, 0.465003], "rpy": [0.0, 0.0, -7.651859], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.740874, -0.113065, 0.765003], "rpy": [0.0, 0.0, -7.651859], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.740874, -0.113065, 1.065003], "rpy": [0.0, 0.0, -7.651859], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.795467, 0.293285, 0.615003], "rpy": [0.0, 0.0, -7.651859], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.686281, -0.519414, 0.615003], "rpy": [0.0, 0.0, -7.651859], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.8, 0.92], "pose": {"position": [0.899449, -0.134369, 0.615003], "rpy": [0.0, 0.0, -7.651859], "degrees": true}}
queries:
  - {"name": "bookshelf_16", "start": [-1.6926799912666142, 1.5506868503436368, 2.0290579815335206, -1.974083720582888, -2.257220498326716, 2.532464272568146, 1.4193927064042275], "goal": [0.956381578678054, 0.9753876608360705, -2.2711399719843026, -1.2497121048221247, 1.8276741786043975, 2.221160464758613, -2.8312495162430174]}
