# box problem 8 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.32, 0.32, 0.02], "pose": {"position": [0.53372, -0.03725, 0.027135], "rpy": [0.0, 0.0, -3.853663], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.374082, -0.026497, 0.127135], "rpy": [0.0, 0.0, -3.853663], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.693358, -0.048004, 0.127135], "rpy": [0.0, 0.0, -3.853663], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.544473, 0.122388, 0.127135], "rpy": [0.0, 0.0, -3.853663], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.522967, -0.196889, 0.127135], "rpy": [0.0, 0.0, -3.853663], "degrees": true}}
queries:
  - {"name": "box_08", "start": [-0.9794236597484579, -0.0864572639059348, 0.0038415637528461796, -1.7898487832546108, 0.00033465424334930694, 1.7033921467867859, 1.0566816510954062], "goal": [-1.372132958843761, 1.7628, 1.694263403713457, -2.0893207777728247, -1.679009136153038, 1.3698742930350658, 2.499973997118083]}
