# window problem 17 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.441003, 0.188358, 0.411222], "rpy": [0.0, 0.0, -7.363893], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.377532, -0.302762, 0.411222], "rpy": [0.0, 0.0, -7.363893], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.176374, 0.284912], "pose": {"position": [0.409268, -0.057202, 0.14666], "rpy": [0.0, 0.0, -7.363893], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.176374, 0.352749], "pose": {"position": [0.409268, -0.057202, 0.641865], "rpy": [0.0, 0.0, -7.363893], "degrees": true}}
queries:
  - {"name": "window_17", "start": [0.041783874785324686, -0.53484694600614, 1.193282652874861, 0.27398968104691196, -0.6769173559141436, 2.733613358620315], "goal": [-0.16910743225662808, 0.49003088499385355, 0.30765012309657835, -0.056671632513433656, -0.7984840981447001, 0.40876938464706364]}
