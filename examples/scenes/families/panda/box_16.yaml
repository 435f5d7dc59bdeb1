# box problem 16 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.32, 0.32, 0.02], "pose": {"position": [0.568383, -0.028737, -0.005603], "rpy": [0.0, 0.0, -4.629621], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.408905, -0.015823, 0.094397], "rpy": [0.0, 0.0, -4.629621], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.727861, -0.041651, 0.094397], "rpy": [0.0, 0.0, -4.629621], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.581298, 0.130741, 0.094397], "rpy": [0.0, 0.0, -4.629621], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.555469, -0.188215, 0.094397], "rpy": [0.0, 0.0, -4.629621], "degrees": true}}
queries:
  - {"name": "box_16", "start": [0.21834217998535063, 1.48387556068419, -2.0613179307952505, -1.7374957487191596, 1.386864169457331, 1.1058246517650598, 2.64076578848731], "goal": [-2.331195287512045, -0.6983093210893603, 2.2644896558406176, -2.130025848790283, 0.8535516336350712, 2.4261510070426735, -0.781141766492771]}
