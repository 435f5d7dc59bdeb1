# box problem 1 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.32, 0.32, 0.02], "pose": {"position": [0.536906, 0.097106, 0.013702], "rpy": [0.0, 0.0, 7.971865], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.378452, 0.074916, 0.113702], "rpy": [0.0, 0.0, 7.971865], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.69536, 0.119296, 0.113702], "rpy": [0.0, 0.0, 7.971865], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.514716, 0.25556, 0.113702], "rpy": [0.0, 0.0, 7.971865], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.559096, -0.061347, 0.113702], "rpy": [0.0, 0.0, 7.971865], "degrees": true}}
queries:
  - {"name": "box_01", "start": [0.468287475677939, 0.17188780610197613, -1.2030255364127564, -1.7870957637495553, 0.16660471511245892, 1.8457653796826083, -1.8130659898176924], "goal": [1.9712717850919277, -1.7628, -1.515276589322079, -2.1572232678281673, -1.7014608487726106, 1.419245296675499, -0.5094778899147323]}
