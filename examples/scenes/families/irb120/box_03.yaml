# box problem 3 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.217076, 0.217076, 0.02], "pose": {"position": [0.383913, -0.000782, 0.014644], "rpy": [0.0, 0.0, -1.837276], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.275431, 0.002698, 0.08248], "rpy": [0.0, 0.0, -1.837276], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.492395, -0.004262, 0.08248], "rpy": [0.0, 0.0, -1.837276], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.387393, 0.1077, 0.08248], "rpy": [0.0, 0.0, -1.837276], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.380433, -0.109264, 0.08248], "rpy": [0.0, 0.0, -1.837276], "degrees": true}}
queries:
  - {"name": "box_03", "start": [-0.9149213999738997, 0.5762505895598996, 0.013522012597062209, -9.183724774394462e-17, 0.981023724637935, -6.165218072315206], "goal": [-0.028898249033910604, 1.0199997138552075, 0.2643161858007973, -6.068793729576175e-14, 0.2864804271388742, 4.203107074172714]}
