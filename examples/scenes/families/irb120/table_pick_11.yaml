# table_pick problem 11 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.417964, -0.054671, 0.203066], "rpy": [0.0, 0.0, -7.579708], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.423247, -0.078126, 0.264119], "rpy": [0.0, 0.0, -7.579708], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.34746, -0.1793, 0.264119], "rpy": [0.0, 0.0, -7.579708], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.376924, 0.146754, 0.264119], "rpy": [0.0, 0.0, -7.579708], "degrees": true}}
queries:
  - {"name": "table_pick_11", "start": [-0.5223718649586477, 0.21621230818358705, -0.07381223258458455, -2.2070941689689858e-16, 1.4283962511958943, -1.093904533858147], "goal": [-0.19970779738456798, 0.3867036210373043, 0.7695872591729014, -0.07363273056276111, -1.1572901875710384, 4.849902577685734]}
