# window problem 7 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.591047, 0.374238, 0.60862], "rpy": [0.0, 0.0, 0.032473], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.591461, -0.355762, 0.60862], "rpy": [0.0, 0.0, 0.032473], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.26, 0.42], "pose": {"position": [0.591254, 0.009238, 0.21862], "rpy": [0.0, 0.0, 0.032473], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.26, 0.52], "pose": {"position": [0.591254, 0.009238, 0.94862], "rpy": [0.0, 0.0, 0.032473], "degrees": true}}
queries:
  - {"name": "window_07", "start": [-0.8350197668993251, -1.7628, 0.9839888888704094, -2.7901182755221536, 2.0768155261746153, 2.5088345968769823, -1.4475026398221795], "goal": [-1.2923202757919188, 1.7628, 1.98499111281899, -2.210980189562408, -2.719180578435682, 2.167636252227297, 2.6361576197521965]}
