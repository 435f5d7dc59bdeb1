# box problem 14 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.32, 0.32, 0.02], "pose": {"position": [0.556467, 0.041987, 0.017124], "rpy": [0.0, 0.0, 3.304004], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.396733, 0.032765, 0.117124], "rpy": [0.0, 0.0, 3.304004], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.716201, 0.051208, 0.117124], "rpy": [0.0, 0.0, 3.304004], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.547246, 0.201721, 0.117124], "rpy": [0.0, 0.0, 3.304004], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.565688, -0.117747, 0.117124], "rpy": [0.0, 0.0, 3.304004], "degrees": true}}
queries:
  - {"name": "box_14", "start": [-1.965897740146897, 0.11460923694812565, 1.113248717278806, -1.5535341922105161, -0.10283370385115653, 1.6041647435049642, -2.894313133328106], "goal": [-1.9246535127485151, -0.8140632238241338, 2.0288676657326827, -2.1288212594361458, 1.0071739925351468, 2.2604769696947655, 0.15313192778665147]}
