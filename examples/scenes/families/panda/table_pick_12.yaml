# table_pick problem 12 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.63743, 0.089874, 0.286692], "rpy": [0.0, 0.0, 7.117861], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.03, "length": 0.14, "pose": {"position": [0.662845, 0.169286, 0.376692], "rpy": [0.0, 0.0, 7.117861], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.03, "length": 0.14, "pose": {"position": [0.700305, -0.178395, 0.376692], "rpy": [0.0, 0.0, 7.117861], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.03, "length": 0.14, "pose": {"position": [0.515648, 0.300833, 0.376692], "rpy": [0.0, 0.0, 7.117861], "degrees": true}}
queries:
  - {"name": "table_pick_12", "start": [0.5685171923059926, -0.21220618668377372, -0.6172889753616045, -1.4520336157209843, -0.12758531509706064, 1.2803665370846982, -0.9578355374907386], "goal": [-1.2300824696037174, -1.7628, 1.4198456573369145, -2.4464909662874765, 2.839705273178109, 2.4597039836087977, -0.9667516944560688]}
