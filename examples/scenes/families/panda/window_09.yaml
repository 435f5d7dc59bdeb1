# window problem 9 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.624467, 0.380784, 0.584943], "rpy": [0.0, 0.0, 0.459362], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.63032, -0.349193, 0.584943], "rpy": [0.0, 0.0, 0.459362], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.26, 0.42], "pose": {"position": [0.627394, 0.015795, 0.194943], "rpy": [0.0, 0.0, 0.459362], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.26, 0.52], "pose": {"position": [0.627394, 0.015795, 0.924943], "rpy": [0.0, 0.0, 0.459362], "degrees": true}}
queries:
  - {"name": "window_09", "start": [1.851909740807511, 1.7546560319402982, -2.0331088454338206, -2.9220591397267563, 2.5854498660267513, 2.0282934219499262, -2.340284099288865], "goal": [1.3790704288991515, 1.3975016504058395, -1.8585710218705604, -2.022380230696616, 2.650672936930333, 2.4212437499470356, 2.724838505343863]}
