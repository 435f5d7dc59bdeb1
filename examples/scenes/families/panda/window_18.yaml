# window problem 18 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.544959, 0.412752, 0.60633], "rpy": [0.0, 0.0, 6.769933], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.631014, -0.312158, 0.60633], "rpy": [0.0, 0.0, 6.769933], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.26, 0.42], "pose": {"position": [0.587986, 0.050297, 0.21633], "rpy": [0.0, 0.0, 6.769933], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.26, 0.52], "pose": {"position": [0.587986, 0.050297, 0.94633], "rpy": [0.0, 0.0, 6.769933], "degrees": true}}
queries:
  - {"name": "window_18", "start": [0.04773677213072207, -0.9439616057930118, 0.00733018741851474, -2.683238310771831, 2.766315314696996, 2.960339392877459, 2.2224056897144036], "goal": [2.0599245854277983, -1.7628, -1.0202458483901464, -2.143836573178846, -2.621988782498174, 2.1000076345302783, -0.4564940740572171]}
