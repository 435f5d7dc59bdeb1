# bookshelf problem 6 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.520207, -0.005785, 0.089219], "rpy": [0.0, 0.0, -0.226474], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.520207, -0.005785, 0.292728], "rpy": [0.0, 0.0, -0.226474], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.520207, -0.005785, 0.496236], "rpy": [0.0, 0.0, -0.226474], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.520207, -0.005785, 0.699745], "rpy": [0.0, 0.0, -0.226474], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.521306, 0.272341, 0.394482], "rpy": [0.0, 0.0, -0.226474], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.519107, -0.283912, 0.394482], "rpy": [0.0, 0.0, -0.226474], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.54269, 0.624094], "pose": {"position": [0.628744, -0.006214, 0.394482], "rpy": [0.0, 0.0, -0.226474], "degrees": true}}
queries:
  - {"name": "bookshelf_06", "start": [0.3928856532470152, 0.37966445758390527, -0.25135026320706033, -1.8671517801017115, 0.4160178014774363, 1.540804122597834], "goal": [0.051534992817748676, 0.4221657167081448, 0.27825130610536053, 0.08596538294866919, -0.7022407277361244, -6.195092821190025]}
