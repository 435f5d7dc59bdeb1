# box problem 17 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.32, 0.32, 0.02], "pose": {"position": [0.521068, 0.05292, -0.006439], "rpy": [0.0, 0.0, 4.530372], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.361568, 0.040282, 0.093561], "rpy": [0.0, 0.0, 4.530372], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.680568, 0.065558, 0.093561], "rpy": [0.0, 0.0, 4.530372], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.50843, 0.21242, 0.093561], "rpy": [0.0, 0.0, 4.530372], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.533706, -0.10658, 0.093561], "rpy": [0.0, 0.0, 4.530372], "degrees": true}}
queries:
  - {"name": "box_17", "start": [-1.465315571511817, -0.3392272071151183, 0.523172080898694, -2.0100067938347834, 0.1687115748366139, 1.7113611639485702, 0.7373621406144395], "goal": [-1.2712988027891552, 1.2387460372933843, 1.3469404195906851, -2.2277880242626953, -1.430742190221631, 1.944716405609617, 2.3970942854606876]}
