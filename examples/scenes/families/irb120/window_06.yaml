# window problem 6 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.422396, 0.194847, 0.393693], "rpy": [0.0, 0.0, -5.554329], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.374465, -0.298033, 0.393693], "rpy": [0.0, 0.0, -5.554329], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.176374, 0.284912], "pose": {"position": [0.39843, -0.051593, 0.129131], "rpy": [0.0, 0.0, -5.554329], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.176374, 0.352749], "pose": {"position": [0.39843, -0.051593, 0.624336], "rpy": [0.0, 0.0, -5.554329], "degrees": true}}
queries:
  - {"name": "window_06", "start": [-0.31955143978075107, 0.17031026433359528, 1.1465098004088903, -0.229734927308516, -1.3232200963737606, 4.194694312510146], "goal": [-0.18874258851314987, 0.4916304060529291, 0.3299011359541588, -0.12507611115727027, -0.8254414086305156, -4.043027417546948]}
