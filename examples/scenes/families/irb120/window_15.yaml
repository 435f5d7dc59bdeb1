# window problem 15 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.421816, 0.216484, 0.416294], "rpy": [0.0, 0.0, -4.394902], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.383869, -0.277265, 0.416294], "rpy": [0.0, 0.0, -4.394902], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.176374, 0.284912], "pose": {"position": [0.402842, -0.030391, 0.151733], "rpy": [0.0, 0.0, -4.394902], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.176374, 0.352749], "pose": {"position": [0.402842, -0.030391, 0.646938], "rpy": [0.0, 0.0, -4.394902], "degrees": true}}
queries:
  - {"name": "window_15", "start": [0.5551607951130366, -0.08053710580850205, 1.167395503236551, -2.4506427790737155, 1.185927538542413, 0.4900532296937357], "goal": [-0.08290926251940584, 0.4095623442567485, 0.44144388948071717, -0.008250205517084995, -0.8510231040818966, -2.600942745743958]}
