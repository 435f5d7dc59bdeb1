# window problem 6 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.62267, 0.287231, 0.580357], "rpy": [0.0, 0.0, -5.554329], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.552013, -0.439341, 0.580357], "rpy": [0.0, 0.0, -5.554329], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.26, 0.42], "pose": {"position": [0.587341, -0.076055, 0.190357], "rpy": [0.0, 0.0, -5.554329], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.26, 0.52], "pose": {"position": [0.587341, -0.076055, 0.920357], "rpy": [0.0, 0.0, -5.554329], "degrees": true}}
queries:
  - {"name": "window_06", "start": [-2.6330891332032516, 1.4840406775732025, 1.9575014486398912, -2.9515023992374982, -2.776753197342244, 2.7118493602565885, -2.8973], "goal": [1.144977466691108, 1.7628, -2.060053656393485, -2.1849042210289156, 2.665564072345909, 2.1220131272503338, 0.1738679321036518]}
