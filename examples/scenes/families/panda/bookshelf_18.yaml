# bookshelf problem 18 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.743535, 0.048487, 0.165163], "rpy": [0.0, 0.0, 4.47501], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.743535, 0.048487, 0.465163], "rpy": [0.0, 0.0, 4.47501], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.743535, 0.048487, 0.765163], "rpy": [0.0, 0.0, 4.47501], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.743535, 0.048487, 1.065163], "rpy": [0.0, 0.0, 4.47501], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.711545, 0.457237, 0.615163], "rpy": [0.0, 0.0, 4.47501], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.775525, -0.360263, 0.615163], "rpy": [0.0, 0.0, 4.47501], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.8, 0.92], "pose": {"position": [0.903047, 0.060971, 0.615163], "rpy": [0.0, 0.0, 4.47501], "degrees": true}}
queries:
  - {"name": "bookshelf_18", "start": [0.6435605171880946, 0.22764636309141406, -1.0089881414733528, -1.0499386011118332, 0.9750527656260382, 2.6224098143155103, 2.308017577275006], "goal": [-0.8533767828769927, 0.8730245355200081, 1.48904500703691, -2.257411124967233, -2.7964673631353456, 1.9315345879341712, -1.1474223640454866]}
