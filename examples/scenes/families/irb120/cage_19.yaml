# cage problem 19 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.29848, 0.29848, 0.027135], "pose": {"position": [0.484701, -0.007345, 0.063829], "rpy": [0.0, 0.0, -1.560626], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.603121, 0.104793, 0.280905], "rpy": [0.0, 0.0, -1.560626], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.596839, -0.125765, 0.280905], "rpy": [0.0, 0.0, -1.560626], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.372563, 0.111074, 0.280905], "rpy": [0.0, 0.0, -1.560626], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.366282, -0.119483, 0.280905], "rpy": [0.0, 0.0, -1.560626], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.257778, 0.257778, 0.02], "pose": {"position": [0.484701, -0.007345, 0.491198], "rpy": [0.0, 0.0, -1.560626], "degrees": true}}
queries:
  - {"name": "cage_19", "start": [-0.03596992825687625, -0.12592108699993557, 0.24646755653590108, 1.478089888567036e-16, 1.4502498572589313, -5.551209993522827], "goal": [-0.0858769126735832, 0.7375640265732394, 0.3452973456274875, -0.06636448441042207, -1.0837733661223212, -4.877786247471541]}
