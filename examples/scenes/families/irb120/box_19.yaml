# box problem 19 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.217076, 0.217076, 0.02], "pose": {"position": [0.361776, -0.011346, -0.001301], "rpy": [0.0, 0.0, -2.660229], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.253355, -0.006309, 0.066535], "rpy": [0.0, 0.0, -2.660229], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.470197, -0.016384, 0.066535], "rpy": [0.0, 0.0, -2.660229], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.366813, 0.097075, 0.066535], "rpy": [0.0, 0.0, -2.660229], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.356738, -0.119767, 0.066535], "rpy": [0.0, 0.0, -2.660229], "degrees": true}}
queries:
  - {"name": "box_19", "start": [-0.9263740149914881, 0.6684333731239569, 0.1718046276849173, -1.8416750656791563e-13, 0.7305583259860051, 0.6825174185480102], "goal": [-0.05639931737685085, 1.0153991183825573, 0.4347221796261296, 4.609959866302255e-13, 0.12067502878585798, 2.211233587486434]}
