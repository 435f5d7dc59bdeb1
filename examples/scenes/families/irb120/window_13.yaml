# window problem 13 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.448019, 0.195803, 0.406436], "rpy": [0.0, 0.0, -6.426342], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.392592, -0.29629, 0.406436], "rpy": [0.0, 0.0, -6.426342], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.176374, 0.284912], "pose": {"position": [0.420305, -0.050243, 0.141875], "rpy": [0.0, 0.0, -6.426342], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.176374, 0.352749], "pose": {"position": [0.420305, -0.050243, 0.63708], "rpy": [0.0, 0.0, -6.426342], "degrees": true}}
queries:
  - {"name": "window_13", "start": [0.4066974206578013, 0.3035722447985137, 0.9344587649213308, 0.543495488072453, -1.2831822489441238, 2.594366428716369], "goal": [-0.08968654057674048, 0.4057905848267684, 0.3114654463926725, 0.034183256074802916, -0.7175455141535713, -4.925929563750654]}
