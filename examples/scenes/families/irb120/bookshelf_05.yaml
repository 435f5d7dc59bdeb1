# bookshelf problem 5 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.505489, 0.052158, 0.09529], "rpy": [0.0, 0.0, 5.779877], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.505489, 0.052158, 0.298799], "rpy": [0.0, 0.0, 5.779877], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.505489, 0.052158, 0.502308], "rpy": [0.0, 0.0, 5.779877], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.505489, 0.052158, 0.705817], "rpy": [0.0, 0.0, 5.779877], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.47748, 0.328872, 0.400553], "rpy": [0.0, 0.0, 5.779877], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.533499, -0.224557, 0.400553], "rpy": [0.0, 0.0, 5.779877], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.54269, 0.624094], "pose": {"position": [0.613475, 0.063088, 0.400553], "rpy": [0.0, 0.0, 5.779877], "degrees": true}}
queries:
  - {"name": "bookshelf_05", "start": [0.4795468805564784, 0.27629942360355386, -0.2086931601498853, 1.4026093155961146, -0.38436983685173015, 2.374073490782377], "goal": [0.4022759898344942, 0.3927630414096095, 0.33376971745218914, 0.43770278767350757, -0.7759051299468688, 2.4648107146544804]}
