# box problem 3 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.32, 0.32, 0.02], "pose": {"position": [0.565941, -0.001153, 0.021587], "rpy": [0.0, 0.0, -1.837276], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.406023, 0.003977, 0.121587], "rpy": [0.0, 0.0, -1.837276], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.725859, -0.006283, 0.121587], "rpy": [0.0, 0.0, -1.837276], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.571071, 0.158765, 0.121587], "rpy": [0.0, 0.0, -1.837276], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.560811, -0.161071, 0.121587], "rpy": [0.0, 0.0, -1.837276], "degrees": true}}
queries:
  - {"name": "box_03", "start": [-1.284430748284854, 0.34084025493159925, 0.485406682745981, -1.225112664816728, -0.1567373075711245, 1.5296113942907803, -2.152872364140463], "goal": [2.0442345796963295, -0.8155480827699227, -2.0225122213225486, -2.0080712272508356, -0.9321201829208333, 2.187312889537297, 2.5565722178817696]}
