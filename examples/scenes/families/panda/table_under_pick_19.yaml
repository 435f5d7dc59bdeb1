# table_under_pick problem 19 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.840934, -0.069331, 0.601519], "rpy": [0.0, 0.0, -4.366197], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.074612, 0.364137, 0.291519], "rpy": [0.0, 0.0, -4.366197], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.006094, -0.533251, 0.291519], "rpy": [0.0, 0.0, -4.366197], "degrees": true}}
queries:
  - {"name": "table_under_pick_19", "start": [-2.367478280028938, -0.3990333323563558, 1.2750860937734463, -0.612779719441076, 0.7043999740571513, 0.6112973011471311, -0.6703086357676012], "goal": [0.483575411346886, 0.3368057120463576, -0.2802108510806975, -2.258054603628168, -2.79369921591431, 2.129339003367983, 1.019154434165236]}
