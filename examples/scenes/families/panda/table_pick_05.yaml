# table_pick problem 5 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.636463, 0.0518, 0.280514], "rpy": [0.0, 0.0, 3.082594], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.03, "length": 0.14, "pose": {"position": [0.702306, 0.006725, 0.370514], "rpy": [0.0, 0.0, 3.082594], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.03, "length": 0.14, "pose": {"position": [0.678996, -0.246123, 0.370514], "rpy": [0.0, 0.0, 3.082594], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.03, "length": 0.14, "pose": {"position": [0.597416, 0.238767, 0.370514], "rpy": [0.0, 0.0, 3.082594], "degrees": true}}
queries:
  - {"name": "table_pick_05", "start": [-0.8976857722771794, -0.6744738769453097, 0.5588299346910158, -1.799006897627167, 0.3596505520666382, 1.2248771698633634, -0.7250015344860574], "goal": [1.5207415990252153, -1.2381925049436762, -1.375158332965795, -2.324222251918671, -2.880980414539042, 2.4709427763080183, -1.0376290912343065]}
