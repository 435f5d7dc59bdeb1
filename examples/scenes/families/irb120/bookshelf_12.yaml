# bookshelf problem 12 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.496512, 0.013564, 0.104009], "rpy": [0.0, 0.0, 0.473433], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.496512, 0.013564, 0.307518], "rpy": [0.0, 0.0, 0.473433], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.496512, 0.013564, 0.511027], "rpy": [0.0, 0.0, 0.473433], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.496512, 0.013564, 0.714536], "rpy": [0.0, 0.0, 0.473433], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.494214, 0.291683, 0.409272], "rpy": [0.0, 0.0, 0.473433], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.49881, -0.264556, 0.409272], "rpy": [0.0, 0.0, 0.473433], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.54269, 0.624094], "pose": {"position": [0.605046, 0.01446, 0.409272], "rpy": [0.0, 0.0, 0.473433], "degrees": true}}
queries:
  - {"name": "bookshelf_12", "start": [-0.34103437983218654, 0.3807914336563823, 0.3629537951439076, -0.4935607137024845, -0.8072366701927525, -2.1484818071299947], "goal": [0.3849294797881909, 0.195717332466888, -0.08927363444408284, -1.8331966647613502, 0.3907256771491391, 4.2661810224371335]}
