# bookshelf problem 8 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.504625, 0.016552, 0.106221], "rpy": [0.0, 0.0, 1.537319], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.504625, 0.016552, 0.30973], "rpy": [0.0, 0.0, 1.537319], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.504625, 0.016552, 0.513239], "rpy": [0.0, 0.0, 1.537319], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.504625, 0.016552, 0.716748], "rpy": [0.0, 0.0, 1.537319], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.497163, 0.29458, 0.411484], "rpy": [0.0, 0.0, 1.537319], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.512086, -0.261477, 0.411484], "rpy": [0.0, 0.0, 1.537319], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.54269, 0.624094], "pose": {"position": [0.613124, 0.019464, 0.411484], "rpy": [0.0, 0.0, 1.537319], "degrees": true}}
queries:
  - {"name": "bookshelf_08", "start": [0.4586558633743907, 0.870763038462628, 0.27894903834175444, 0.46759144921372997, -1.190464677306554, 0.44897240904323005], "goal": [-0.3970780405714657, 0.3538469553767489, -0.2867734994762664, 1.7182398199553675, 0.42886492479419946, 2.7992266215292494]}
