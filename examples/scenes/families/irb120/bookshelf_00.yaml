# bookshelf problem 0 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.494123, -0.001268, 0.097058], "rpy": [0.0, 0.0, 1.620627], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.494123, -0.001268, 0.300567], "rpy": [0.0, 0.0, 1.620627], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.494123, -0.001268, 0.504076], "rpy": [0.0, 0.0, 1.620627], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.494123, -0.001268, 0.707585], "rpy": [0.0, 0.0, 1.620627], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.486257, 0.276749, 0.402322], "rpy": [0.0, 0.0, 1.620627], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.501989, -0.279286, 0.402322], "rpy": [0.0, 0.0, 1.620627], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.54269, 0.624094], "pose": {"position": [0.602618, 0.001801, 0.402322], "rpy": [0.0, 0.0, 1.620627], "degrees": true}}
queries:
  - {"name": "bookshelf_00", "start": [-0.14542280795830584, 0.08641010320444387, -0.006686453969712361, -1.1447493327189084, -0.1909614533289535, 1.2093041317239415], "goal": [-0.45548038489810055, 0.44903943359799164, 0.26506874478458875, 2.4655017543261644, 0.8379829855725539, 1.0718649090820582]}
