# cage problem 8 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.29848, 0.29848, 0.027135], "pose": {"position": [0.480851, 0.045569, 0.079202], "rpy": [0.0, 0.0, 3.165103], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.589629, 0.167082, 0.296278], "rpy": [0.0, 0.0, 3.165103], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.602364, -0.063209, 0.296278], "rpy": [0.0, 0.0, 3.165103], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.359338, 0.154348, 0.296278], "rpy": [0.0, 0.0, 3.165103], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.372072, -0.075944, 0.296278], "rpy": [0.0, 0.0, 3.165103], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.257778, 0.257778, 0.02], "pose": {"position": [0.480851, 0.045569, 0.506571], "rpy": [0.0, 0.0, 3.165103], "degrees": true}}
queries:
  - {"name": "cage_08", "start": [0.3021099738928439, -0.049319670895435125, 0.14180920948722334, -1.9829381452570568e-16, 1.4783067882031082, -2.0290537535243662], "goal": [0.01450839332674879, 0.5984652667468225, 0.4711471028355933, -0.04643746685217769, -1.0700667345136137, -5.709155131614415]}
