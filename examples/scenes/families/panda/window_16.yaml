# window problem 16 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.609502, 0.367619, 0.606241], "rpy": [0.0, 0.0, 2.143342], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.636803, -0.361871, 0.606241], "rpy": [0.0, 0.0, 2.143342], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.26, 0.42], "pose": {"position": [0.623152, 0.002874, 0.216241], "rpy": [0.0, 0.0, 2.143342], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.26, 0.52], "pose": {"position": [0.623152, 0.002874, 0.946241], "rpy": [0.0, 0.0, 2.143342], "degrees": true}}
queries:
  - {"name": "window_16", "start": [-0.5502299557983278, -1.1724862730576244, 0.9885716813744191, -2.479742377181474, 2.336296549996388, 3.092700231051956, -0.262346902502789], "goal": [-1.7492850908655626, -1.3237354167094288, 1.2139635917120541, -2.0645497345056913, 2.570922469911776, 2.3341902304324287, -0.10413041469836831]}
