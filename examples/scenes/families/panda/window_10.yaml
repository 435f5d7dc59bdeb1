# window problem 10 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.633614, 0.287048, 0.599982], "rpy": [0.0, 0.0, -4.890019], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.571387, -0.440295, 0.599982], "rpy": [0.0, 0.0, -4.890019], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.26, 0.42], "pose": {"position": [0.602501, -0.076623, 0.209982], "rpy": [0.0, 0.0, -4.890019], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.26, 0.52], "pose": {"position": [0.602501, -0.076623, 0.939982], "rpy": [0.0, 0.0, -4.890019], "degrees": true}}
queries:
  - {"name": "window_10", "start": [-0.1539227975684059, -1.1184351465052544, 0.3392326690952888, -2.781005932189264, -2.4092253925568166, 3.0209215775358556, 0.12193500214800779], "goal": [1.7003365689883176, -1.5279757396197695, -1.253983329689021, -2.06432652958796, -2.6779338605485394, 2.366220724446424, 1.1877198426804285]}
