# bookshelf problem 10 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.523429, -0.009724, 0.103478], "rpy": [0.0, 0.0, -2.635396], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.523429, -0.009724, 0.306987], "rpy": [0.0, 0.0, -2.635396], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.523429, -0.009724, 0.510495], "rpy": [0.0, 0.0, -2.635396], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.523429, -0.009724, 0.714004], "rpy": [0.0, 0.0, -2.635396], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.536217, 0.26811, 0.408741], "rpy": [0.0, 0.0, -2.635396], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.51064, -0.287559, 0.408741], "rpy": [0.0, 0.0, -2.635396], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.54269, 0.624094], "pose": {"position": [0.631852, -0.014715, 0.408741], "rpy": [0.0, 0.0, -2.635396], "degrees": true}}
queries:
  - {"name": "bookshelf_10", "start": [0.18471563865166582, 0.921853865687761, 0.3264292872097548, 0.24277845803411893, -1.2571247185790864, -3.5110072546800484], "goal": [0.35298257201013555, 0.4192755895824642, 0.28515357464587154, -2.5645113088141214, 0.7924063489598993, 1.6518784016942982]}
