# window problem 4 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.37467, 0.275894, 0.414902], "rpy": [0.0, 0.0, 3.90639], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.408407, -0.218161, 0.414902], "rpy": [0.0, 0.0, 3.90639], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.176374, 0.284912], "pose": {"position": [0.391539, 0.028866, 0.150341], "rpy": [0.0, 0.0, 3.90639], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.176374, 0.352749], "pose": {"position": [0.391539, 0.028866, 0.645545], "rpy": [0.0, 0.0, 3.90639], "degrees": true}}
queries:
  - {"name": "window_04", "start": [-0.34758852484438596, -0.05341810953962113, 1.193179645355474, -0.4523480812757421, -1.1786027598656093, 2.351184245531457], "goal": [0.1477996952887049, 0.37221892564256964, 0.3940742758740416, 0.1145539945342671, -0.7695790454629108, -3.7769724010328676]}
