# box problem 2 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.217076, 0.217076, 0.02], "pose": {"position": [0.389919, 0.011318, 0.014066], "rpy": [0.0, 0.0, 1.167904], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.281404, 0.009106, 0.081902], "rpy": [0.0, 0.0, 1.167904], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.498435, 0.013531, 0.081902], "rpy": [0.0, 0.0, 1.167904], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.387707, 0.119834, 0.081902], "rpy": [0.0, 0.0, 1.167904], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.392131, -0.097197, 0.081902], "rpy": [0.0, 0.0, 1.167904], "degrees": true}}
queries:
  - {"name": "box_02", "start": [-0.7262839249179993, 0.5486452979517882, 0.2661540118572889, 1.0348658649699509e-15, 0.7559970169858194, -0.49793341871505137], "goal": [-0.004497541950154345, 1.0603510720681126, 0.14746642810523233, 1.2444739329453514e-16, 0.36297882662155156, -3.343669144788766]}
