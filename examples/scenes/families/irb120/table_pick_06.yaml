# table_pick problem 6 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.449165, 0.000603, 0.197601], "rpy": [0.0, 0.0, -1.373249], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.457833, 0.00458, 0.258654], "rpy": [0.0, 0.0, -1.373249], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.383934, -0.123478, 0.258654], "rpy": [0.0, 0.0, -1.373249], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.400186, 0.133105, 0.258654], "rpy": [0.0, 0.0, -1.373249], "degrees": true}}
queries:
  - {"name": "table_pick_06", "start": [0.12857864497191096, 0.22203023613685893, 0.001052233906122304, 7.103631568343484e-12, 1.3477138567486733, 6.277562907643237], "goal": [0.04696211230165771, 0.41487231393651147, 0.6691856541021818, 0.0802121638386258, -1.0853881702119188, -1.975851234563158]}
