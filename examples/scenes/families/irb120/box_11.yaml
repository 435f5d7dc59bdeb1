# box problem 11 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.217076, 0.217076, 0.02], "pose": {"position": [0.36359, -0.032845, 0.013757], "rpy": [0.0, 0.0, -5.181022], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.255496, -0.023044, 0.081594], "rpy": [0.0, 0.0, -5.181022], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.217076, 0.14924], "pose": {"position": [0.471685, -0.042647, 0.081594], "rpy": [0.0, 0.0, -5.181022], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.373392, 0.075249, 0.081594], "rpy": [0.0, 0.0, -5.181022], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.217076, 0.02, 0.14924], "pose": {"position": [0.353789, -0.14094, 0.081594], "rpy": [0.0, 0.0, -5.181022], "degrees": true}}
queries:
  - {"name": "box_11", "start": [-1.0508670361905483, 0.5201678158862242, 0.06757478553504274, -1.94735927594007e-16, 0.9830537253736298, -0.6494298855545355], "goal": [-0.06695048840558737, 1.0255721810159524, 0.4112860499706268, 8.849372946719171e-12, 0.13393809580771207, -5.458096852863541]}
