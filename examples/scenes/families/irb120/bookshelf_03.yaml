# bookshelf problem 3 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.496219, -0.023746, 0.089599], "rpy": [0.0, 0.0, -2.353522], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.496219, -0.023746, 0.293108], "rpy": [0.0, 0.0, -2.353522], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.496219, -0.023746, 0.496616], "rpy": [0.0, 0.0, -2.353522], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.496219, -0.023746, 0.700125], "rpy": [0.0, 0.0, -2.353522], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.50764, 0.254148, 0.394862], "rpy": [0.0, 0.0, -2.353522], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.484798, -0.30164, 0.394862], "rpy": [0.0, 0.0, -2.353522], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.54269, 0.624094], "pose": {"position": [0.604665, -0.028203, 0.394862], "rpy": [0.0, 0.0, -2.353522], "degrees": true}}
queries:
  - {"name": "bookshelf_03", "start": [0.35949187599264226, 0.19709961621192168, -0.08693582888781705, 1.3167809679178755, -0.41464995702908947, -1.084936817619087], "goal": [0.03230380565045732, 0.353861446769073, 0.401526639073122, 0.10681994623582497, -0.7582414798537567, -3.545956879657479]}
