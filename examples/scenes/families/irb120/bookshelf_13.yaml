# bookshelf problem 13 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.501986, 0.064859, 0.094687], "rpy": [0.0, 0.0, 6.424124], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.501986, 0.064859, 0.298195], "rpy": [0.0, 0.0, 6.424124], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.501986, 0.064859, 0.501704], "rpy": [0.0, 0.0, 6.424124], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.501986, 0.064859, 0.705213], "rpy": [0.0, 0.0, 6.424124], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.470867, 0.341241, 0.39995], "rpy": [0.0, 0.0, 6.424124], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.533105, -0.211524, 0.39995], "rpy": [0.0, 0.0, 6.424124], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.54269, 0.624094], "pose": {"position": [0.609843, 0.077003, 0.39995], "rpy": [0.0, 0.0, 6.424124], "degrees": true}}
queries:
  - {"name": "bookshelf_13", "start": [-0.02904525944135974, 0.37330190565191246, 0.41939086948818666, -0.19694117295355099, -0.8024495211285905, -3.5326837628414336], "goal": [0.45715369245302934, 0.2799998049325587, -0.25398681819789415, 1.4985531559059722, -0.34597167004439305, -5.763312366862259]}
