# cage problem 14 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.29848, 0.29848, 0.027135], "pose": {"position": [0.46296, 0.005564, 0.06085], "rpy": [0.0, 0.0, -0.562269], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.579408, 0.119748, 0.277926], "rpy": [0.0, 0.0, -0.562269], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.577145, -0.110884, 0.277926], "rpy": [0.0, 0.0, -0.562269], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.348776, 0.122012, 0.277926], "rpy": [0.0, 0.0, -0.562269], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.346513, -0.10862, 0.277926], "rpy": [0.0, 0.0, -0.562269], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.257778, 0.257778, 0.02], "pose": {"position": [0.46296, 0.005564, 0.488218], "rpy": [0.0, 0.0, -0.562269], "degrees": true}}
queries:
  - {"name": "cage_14", "start": [0.35782568779242946, -0.16239209894992251, 0.25089983981529723, 2.241852457799226e-16, 1.4822885859295218, -4.772488999799697], "goal": [-0.0636090378079491, 0.5884683663953733, 0.615486494169054, -0.05762181654920693, -1.2045106471236502, 4.889837605472402]}
