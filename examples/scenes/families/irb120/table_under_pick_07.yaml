# table_under_pick problem 7 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.577049, 0.011735, 0.395126], "rpy": [0.0, 0.0, -0.487847], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.715316, 0.315831, 0.184834], "rpy": [0.0, 0.0, -0.487847], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.027135, 0.027135, 0.39345], "pose": {"position": [0.710118, -0.294673, 0.184834], "rpy": [0.0, 0.0, -0.487847], "degrees": true}}
queries:
  - {"name": "table_under_pick_07", "start": [-0.26965327791324384, 0.06483678950011569, 0.042489251600411046, -1.0205325659628012e-17, 1.4634702856943702, -6.298687500903521], "goal": [-0.15640846259655394, 1.09487751272781, 0.21574858477170156, -0.15296579657760762, -1.3135309624568923, 3.890373559350295]}
