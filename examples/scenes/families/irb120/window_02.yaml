# window problem 2 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.426144, 0.191673, 0.412572], "rpy": [0.0, 0.0, -5.140801], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.381772, -0.30154, 0.412572], "rpy": [0.0, 0.0, -5.140801], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.176374, 0.284912], "pose": {"position": [0.403958, -0.054933, 0.148011], "rpy": [0.0, 0.0, -5.140801], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.176374, 0.352749], "pose": {"position": [0.403958, -0.054933, 0.643215], "rpy": [0.0, 0.0, -5.140801], "degrees": true}}
queries:
  - {"name": "window_02", "start": [-0.3014359717489864, 0.08080089844106386, 1.0652700421455568, -0.2316565765497873, -1.1561457839942144, -3.8707664259443986], "goal": [-0.1676217119182616, 0.40709232603269774, 0.2803189912181649, -0.12239693417101648, -0.6910967495637415, 2.838014808649324]}
