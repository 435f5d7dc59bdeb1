# window problem 13 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.660441, 0.288641, 0.599143], "rpy": [0.0, 0.0, -6.426342], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.47, 1.2], "pose": {"position": [0.578735, -0.436772, 0.599143], "rpy": [0.0, 0.0, -6.426342], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.26, 0.42], "pose": {"position": [0.619588, -0.074066, 0.209143], "rpy": [0.0, 0.0, -6.426342], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.26, 0.52], "pose": {"position": [0.619588, -0.074066, 0.939143], "rpy": [0.0, 0.0, -6.426342], "degrees": true}}
queries:
  - {"name": "window_13", "start": [-2.80982661286624, 1.4199209417126766, 2.5783134422680902, -3.0006792622100784, -2.2083196540456838, 2.771492235424788, -2.8973], "goal": [-1.8265226340387608, -0.5969821822370802, 1.5049264821025317, -1.8227393269371508, 2.624465557988759, 2.761946990745035, 0.1024044551047125]}
