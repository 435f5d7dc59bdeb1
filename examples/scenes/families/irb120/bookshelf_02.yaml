# bookshelf problem 2 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.4919, -0.056034, 0.100799], "rpy": [0.0, 0.0, -6.801967], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.4919, -0.056034, 0.304308], "rpy": [0.0, 0.0, -6.801967], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.4919, -0.056034, 0.507817], "rpy": [0.0, 0.0, -6.801967], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.4919, -0.056034, 0.711325], "rpy": [0.0, 0.0, -6.801967], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.524841, 0.220137, 0.406062], "rpy": [0.0, 0.0, -6.801967], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.458959, -0.332205, 0.406062], "rpy": [0.0, 0.0, -6.801967], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.54269, 0.624094], "pose": {"position": [0.599674, -0.068889, 0.406062], "rpy": [0.0, 0.0, -6.801967], "degrees": true}}
queries:
  - {"name": "bookshelf_02", "start": [-0.40925769515553506, 0.9110728029413454, 0.36083810199239447, -0.3032248038114411, -1.2847990850245214, 1.1738178373258057], "goal": [-0.40000932529748795, 0.24671706868941876, -0.2371823175361939, -1.5378113615639377, -0.28144986820654283, -6.531654519471493]}
