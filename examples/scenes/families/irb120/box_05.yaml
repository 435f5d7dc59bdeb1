# box problem 5 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.217076, 0.217076, 0.02], "pose": {"position": [0.372429, -0.065974, 0.015438], "rpy": [0.0, 0.0, -7.173069], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.26474, -0.052421, 0.083274], "rpy": [0.0, 0.0, -7.173069], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.480118, -0.079527, 0.083274], "rpy": [0.0, 0.0, -7.173069], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.385982, 0.041714, 0.083274], "rpy": [0.0, 0.0, -7.173069], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.358876, -0.173663, 0.083274], "rpy": [0.0, 0.0, -7.173069], "degrees": true}}
queries:
  - {"name": "box_05", "start": [-0.9715470021105509, 0.5738706349748406, 0.11594906544944032, -4.4737231272999384e-14, 0.8809766263706055, -1.7972731071569155], "goal": [-0.16539145919992268, 1.1023665965323712, 0.1656712626039902, 3.1414239764774096e-12, 0.3027584676582439, 4.436702525744095]}
