# bookshelf problem 1 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.520378, 0.032415, 0.094646], "rpy": [0.0, 0.0, 5.310619], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.520378, 0.032415, 0.298155], "rpy": [0.0, 0.0, 5.310619], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.520378, 0.032415, 0.501664], "rpy": [0.0, 0.0, 5.310619], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.520378, 0.032415, 0.705172], "rpy": [0.0, 0.0, 5.310619], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.494636, 0.30935, 0.399909], "rpy": [0.0, 0.0, 5.310619], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.54612, -0.244519, 0.399909], "rpy": [0.0, 0.0, 5.310619], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.54269, 0.624094], "pose": {"position": [0.62845, 0.042461, 0.399909], "rpy": [0.0, 0.0, 5.310619], "degrees": true}}
queries:
  - {"name": "bookshelf_01", "start": [-0.2747545933669114, 0.9554137193917344, 0.2126174333172323, 2.745322017808446, 1.1963042686525265, 2.4852804501956243], "goal": [0.20025226292771375, 0.3037466089876884, 0.36296464142056073, 0.1728696997198378, -0.674021837104531, 3.590609115538306]}
