# bookshelf problem 13 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.739997, 0.095611, 0.139581], "rpy": [0.0, 0.0, 6.424124], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.739997, 0.095611, 0.439581], "rpy": [0.0, 0.0, 6.424124], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.739997, 0.095611, 0.739581], "rpy": [0.0, 0.0, 6.424124], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.739997, 0.095611, 1.039581], "rpy": [0.0, 0.0, 6.424124], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.694123, 0.503036, 0.589581], "rpy": [0.0, 0.0, 6.424124], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.785871, -0.311815, 0.589581], "rpy": [0.0, 0.0, 6.424124], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.8, 0.92], "pose": {"position": [0.898992, 0.113513, 0.589581], "rpy": [0.0, 0.0, 6.424124], "degrees": true}}
queries:
  - {"name": "bookshelf_13", "start": [-0.872536826290865, -0.25079909008365775, 0.8241787003122668, -2.0329622766309496, 2.636606783166345, 2.7770261433828196, -2.2223335335918777], "goal": [1.5945097575664966, 0.43109407236577024, -1.5334967858671509, -1.2087771208401814, 0.13399546592636483, 2.813775788155872, 0.699025426587407]}
