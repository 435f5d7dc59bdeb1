# cage problem 12 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.29848, 0.29848, 0.027135], "pose": {"position": [0.493977, -0.010679, 0.063027], "rpy": [0.0, 0.0, -1.859656], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.612981, 0.100839, 0.280103], "rpy": [0.0, 0.0, -1.859656], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.605496, -0.129682, 0.280103], "rpy": [0.0, 0.0, -1.859656], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.382459, 0.108324, 0.280103], "rpy": [0.0, 0.0, -1.859656], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.374974, -0.122198, 0.280103], "rpy": [0.0, 0.0, -1.859656], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.257778, 0.257778, 0.02], "pose": {"position": [0.493977, -0.010679, 0.490395], "rpy": [0.0, 0.0, -1.859656], "degrees": true}}
queries:
  - {"name": "cage_12", "start": [-0.01232122258593056, -0.1669982914700216, 0.24859955800432643, 2.3570091426356685e-14, 1.4891950602605382, -5.4361400560197195], "goal": [-0.07826970640895048, 0.747231420435942, 0.301189818457394, -0.05285026216566868, -1.0490251866589793, -3.819164359421636]}
