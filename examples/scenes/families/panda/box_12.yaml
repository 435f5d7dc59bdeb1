# box problem 12 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.32, 0.32, 0.02], "pose": {"position": [0.575198, -0.017766, 0.000955], "rpy": [0.0, 0.0, 0.239956], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.415199, -0.018436, 0.100955], "rpy": [0.0, 0.0, 0.239956], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.735196, -0.017096, 0.100955], "rpy": [0.0, 0.0, 0.239956], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.574528, 0.142232, 0.100955], "rpy": [0.0, 0.0, 0.239956], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.575868, -0.177765, 0.100955], "rpy": [0.0, 0.0, 0.239956], "degrees": true}}
queries:
  - {"name": "box_12", "start": [-0.4378217880082084, 1.673734389061246, -2.7313916470933677, -1.3625488476613719, 2.2006310420305244, 0.5130858099465644, 2.3976635621118483], "goal": [-1.1293821943691358, 1.061865939407614, 1.238129740461063, -1.9554092130643643, -1.1752453536627883, 2.03438142951176, -1.915627230896787]}
