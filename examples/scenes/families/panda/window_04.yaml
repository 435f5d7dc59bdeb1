# window problem 4 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.552316, 0.406705, 0.611623], "rpy": [0.0, 0.0, 3.90639], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.602048, -0.321599, 0.611623], "rpy": [0.0, 0.0, 3.90639], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.26, 0.42], "pose": {"position": [0.577182, 0.042553, 0.221623], "rpy": [0.0, 0.0, 3.90639], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.26, 0.52], "pose": {"position": [0.577182, 0.042553, 0.951623], "rpy": [0.0, 0.0, 3.90639], "degrees": true}}
queries:
  - {"name": "window_04", "start": [-0.43426300716316957, -1.5013588486435405, 0.23210052323611013, -3.046722868054425, -1.3830844681563774, 3.6227406405705116, -1.1828574842090827], "goal": [1.6639076622039237, -1.139924731149716, -1.2055638788340544, -2.088927006251316, -2.489395633815882, 2.49268385921948, 0.9330652013911397]}
