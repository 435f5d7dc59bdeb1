# box problem 9 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.217076, 0.217076, 0.02], "pose": {"position": [0.354901, -0.00256, 0.009061], "rpy": [0.0, 0.0, 1.626202], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.246407, -0.005641, 0.076897], "rpy": [0.0, 0.0, 1.626202], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.463395, 0.00052, 0.076897], "rpy": [0.0, 0.0, 1.626202], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.351821, 0.105934, 0.076897], "rpy": [0.0, 0.0, 1.626202], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.357981, -0.111055, 0.076897], "rpy": [0.0, 0.0, 1.626202], "degrees": true}}
queries:
  - {"name": "box_09", "start": [-0.9005388250035373, 0.7207957509637003, 0.04040842414034593, 5.696661101501933e-14, 0.8095921516908136, 0.44335871559691215], "goal": [-0.07741928596898143, 1.0871718212828136, 0.25506349191827815, -4.637296486716678e-12, 0.22856101358869904, -4.664251372411955]}
