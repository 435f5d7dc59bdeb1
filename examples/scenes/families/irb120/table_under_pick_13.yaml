# table_under_pick problem 13 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.558966, -0.071509, 0.393572], "rpy": [0.0, 0.0, -7.694796], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.73429, 0.21284, 0.183279], "rpy": [0.0, 0.0, -7.694796], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.652543, -0.392189, 0.183279], "rpy": [0.0, 0.0, -7.694796], "degrees": true}}
queries:
  - {"name": "table_under_pick_13", "start": [-0.46952421074355105, -0.15532043324634703, 0.3134387582815585, 1.5783220186398527e-16, 1.412678001759685, 2.26456722381717], "goal": [-0.450792683661492, 1.0026451039085489, 0.3431938250046276, -0.32411906511499633, -1.3571898223349943, 2.289098190792182]}
