# box problem 6 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.32, 0.32, 0.02], "pose": {"position": [0.52189, 0.016789, 0.020292], "rpy": [0.0, 0.0, -0.504421], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.361896, 0.018197, 0.120292], "rpy": [0.0, 0.0, -0.504421], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.681884, 0.01538, 0.120292], "rpy": [0.0, 0.0, -0.504421], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.523299, 0.176782, 0.120292], "rpy": [0.0, 0.0, -0.504421], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.520481, -0.143205, 0.120292], "rpy": [0.0, 0.0, -0.504421], "degrees": true}}
queries:
  - {"name": "box_06", "start": [2.4476586590297758, 0.11153801944414836, 2.8973, -1.9381423451837694, -0.027854302782266922, 1.8297937694472166, 2.02985595040452], "goal": [-2.01440367739337, -0.6611382396075173, 2.028828044737539, -2.3081619410257344, 0.9405817922062871, 2.3915435454236142, -0.8286402924159508]}
