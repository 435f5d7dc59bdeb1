# table_pick problem 2 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.441033, 0.019299, 0.195506], "rpy": [0.0, 0.0, 2.516146], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.445332, 0.011589, 0.256559], "rpy": [0.0, 0.0, 2.516146], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.463426, -0.17159, 0.256559], "rpy": [0.0, 0.0, 2.516146], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.444064, 0.142615, 0.256559], "rpy": [0.0, 0.0, 2.516146], "degrees": true}}
queries:
  - {"name": "table_pick_02", "start": [0.08319803608392012, 0.12963674737357586, 0.15675076221078676, -2.00852478340981e-16, 1.2844088172105337, 4.104361353200655], "goal": [0.005123607239035277, 0.46836979336452134, 0.6874543157491391, -0.0423849696591852, -1.1561555118071851, -5.338712236936889]}
