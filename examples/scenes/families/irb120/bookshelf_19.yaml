# bookshelf problem 19 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.49247, 0.00296, 0.113854], "rpy": [0.0, 0.0, 1.606306], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.49247, 0.00296, 0.317363], "rpy": [0.0, 0.0, 1.606306], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.49247, 0.00296, 0.520872], "rpy": [0.0, 0.0, 1.606306], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.49247, 0.00296, 0.72438], "rpy": [0.0, 0.0, 1.606306], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.484673, 0.280979, 0.419117], "rpy": [0.0, 0.0, 1.606306], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.500266, -0.275059, 0.419117], "rpy": [0.0, 0.0, 1.606306], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.54269, 0.624094], "pose": {"position": [0.600965, 0.006002, 0.419117], "rpy": [0.0, 0.0, 1.606306], "degrees": true}}
queries:
  - {"name": "bookshelf_19", "start": [-0.30228886384446313, 0.699176368667101, 0.5268278987661438, -0.34938302764758905, -1.245354220878317, -5.492023209968841], "goal": [-0.1764714972712265, 0.24881900033496848, 0.32790821348712806, -0.36346533647808527, -0.6080148641351284, 4.303860585696904]}
