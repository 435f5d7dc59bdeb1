# bookshelf problem 14 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.504807, 0.012727, 0.089403], "rpy": [0.0, 0.0, 0.98248], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.504807, 0.012727, 0.292912], "rpy": [0.0, 0.0, 0.98248], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.504807, 0.012727, 0.496421], "rpy": [0.0, 0.0, 0.98248], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.504807, 0.012727, 0.69993], "rpy": [0.0, 0.0, 0.98248], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.500038, 0.290815, 0.394667], "rpy": [0.0, 0.0, 0.98248], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.509576, -0.26536, 0.394667], "rpy": [0.0, 0.0, 0.98248], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.54269, 0.624094], "pose": {"position": [0.613329, 0.014588, 0.394667], "rpy": [0.0, 0.0, 0.98248], "degrees": true}}
queries:
  - {"name": "bookshelf_14", "start": [0.24828987471699768, 0.825390228103074, 0.4580086919558192, 0.24065815697581033, -1.2912507595962608, -5.19808667129989], "goal": [-0.03715686381087978, 0.38226090655889594, 0.4242950462402039, -0.07515558519016109, -0.8079680230713302, -2.5285777675628385]}
