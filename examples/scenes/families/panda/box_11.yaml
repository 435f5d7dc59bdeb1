# box problem 11 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.32, 0.32, 0.02], "pose": {"position": [0.535982, -0.048419, 0.02028], "rpy": [0.0, 0.0, -5.181022], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.376636, -0.03397, 0.12028], "rpy": [0.0, 0.0, -5.181022], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.695329, -0.062867, 0.12028], "rpy": [0.0, 0.0, -5.181022], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.550431, 0.110928, 0.12028], "rpy": [0.0, 0.0, -5.181022], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.521534, -0.207765, 0.12028], "rpy": [0.0, 0.0, -5.181022], "degrees": true}}
queries:
  - {"name": "box_11", "start": [1.3243995808452314, -1.2222372453449115, -1.0216238419835109, -1.1889952496191607, -1.404981274098843, 0.9489655263014459, -2.43044799186202], "goal": [1.6521647973039777, -0.972250722830621, -1.7403370438716526, -2.26120939198065, -1.1693980611891144, 2.0559040715449597, -2.6057891508299273]}
