# cage problem 0 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.29848, 0.29848, 0.027135], "pose": {"position": [0.486638, 0.044999, 0.062867], "rpy": [0.0, 0.0, 6.319564], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.588565, 0.172313, 0.279943], "rpy": [0.0, 0.0, 6.319564], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.613953, -0.056928, 0.279943], "rpy": [0.0, 0.0, 6.319564], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.359323, 0.146926, 0.279943], "rpy": [0.0, 0.0, 6.319564], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.384711, -0.082316, 0.279943], "rpy": [0.0, 0.0, 6.319564], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.257778, 0.257778, 0.02], "pose": {"position": [0.486638, 0.044999, 0.490236], "rpy": [0.0, 0.0, 6.319564], "degrees": true}}
queries:
  - {"name": "cage_00", "start": [0.26487387341754837, -0.12507577544753593, 0.25284452361642795, 2.3315767057556283e-16, 1.4430275786260047, -3.0469786864482127], "goal": [0.060436920888629724, 0.6441118475109936, 0.36228691981547245, -0.05899287960859806, -1.0071853575410954, -1.809391121229486]}
