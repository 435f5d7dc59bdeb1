# window problem 11 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.409606, 0.229681, 0.401278], "rpy": [0.0, 0.0, -2.150088], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.391027, -0.265175, 0.401278], "rpy": [0.0, 0.0, -2.150088], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.176374, 0.284912], "pose": {"position": [0.400316, -0.017747, 0.136717], "rpy": [0.0, 0.0, -2.150088], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.176374, 0.352749], "pose": {"position": [0.400316, -0.017747, 0.631921], "rpy": [0.0, 0.0, -2.150088], "degrees": true}}
queries:
  - {"name": "window_11", "start": [-0.4377176906197029, -0.5741408089028627, 1.1903117181751046, 2.5097275940238295, 0.7202899438657544, 2.4466440642483374], "goal": [-0.05730087395495934, 0.41372240636500623, 0.3627693711633922, -0.028214357889890216, -0.7766907855592686, 0.47798182918469123]}
