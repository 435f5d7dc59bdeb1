# table_under_pick problem 12 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.830434, -0.117764, 0.58567], "rpy": [0.0, 0.0, -6.412743], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.079443, 0.307082, 0.27567], "rpy": [0.0, 0.0, -6.412743], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.04, 0.04, 0.58], "pose": {"position": [0.978923, -0.587286, 0.27567], "rpy": [0.0, 0.0, -6.412743], "degrees": true}}
queries:
  - {"name": "table_under_pick_12", "start": [0.4136683133010571, 0.5845674640426451, -1.9716204725531725, -0.5391854422199075, 1.124035089994616, 0.5984912196215854, -1.5007372623373505], "goal": [-1.6001521104154757, 1.7628, 1.3561206060760302, -2.220158115160149, 2.8052624379626265, 2.3802525369626726, 0.8869718540682785]}
