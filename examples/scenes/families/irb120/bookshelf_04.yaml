# bookshelf problem 4 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.517559, -0.075496, 0.09249], "rpy": [0.0, 0.0, -7.188013], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.517559, -0.075496, 0.295999], "rpy": [0.0, 0.0, -7.188013], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.517559, -0.075496, 0.499507], "rpy": [0.0, 0.0, -7.188013], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.517559, -0.075496, 0.703016], "rpy": [0.0, 0.0, -7.188013], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.55236, 0.200447, 0.397753], "rpy": [0.0, 0.0, -7.188013], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.482758, -0.351439, 0.397753], "rpy": [0.0, 0.0, -7.188013], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.54269, 0.624094], "pose": {"position": [0.625244, -0.089077, 0.397753], "rpy": [0.0, 0.0, -7.188013], "degrees": true}}
queries:
  - {"name": "bookshelf_04", "start": [0.2401330000693338, 0.8941754188192197, 0.3181245153157421, -2.7535371034409697, 1.2369502163572033, 0.2816357178249853], "goal": [-0.08399320123785098, 0.3576885320269203, 0.3515080284243956, 0.06361723511275368, -0.7101974495221636, -1.8030255258208476]}
