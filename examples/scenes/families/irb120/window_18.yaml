# window problem 18 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.36968, 0.279995, 0.411312], "rpy": [0.0, 0.0, 6.769933], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.428056, -0.211756, 0.411312], "rpy": [0.0, 0.0, 6.769933], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.176374, 0.284912], "pose": {"position": [0.398868, 0.03412, 0.14675], "rpy": [0.0, 0.0, 6.769933], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.176374, 0.352749], "pose": {"position": [0.398868, 0.03412, 0.641955], "rpy": [0.0, 0.0, 6.769933], "degrees": true}}
queries:
  - {"name": "window_18", "start": [-0.029307298626351643, -0.12846207893218162, 1.0781448623028094, -0.18066642798965515, -0.957427899759536, -5.117048335194233], "goal": [0.03629732463618597, 0.3677266745282796, 0.3228036497968753, -0.12810246914254544, -0.6945734207610967, 2.882539448666257]}
