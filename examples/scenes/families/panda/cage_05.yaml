# cage problem 5 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.44, 0.44, 0.04], "pose": {"position": [0.682092, -0.036036, 0.084625], "rpy": [0.0, 0.0, -2.263378], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.858673, 0.127117, 0.404625], "rpy": [0.0, 0.0, -2.263378], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.845245, -0.212617, 0.404625], "rpy": [0.0, 0.0, -2.263378], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.518938, 0.140545, 0.404625], "rpy": [0.0, 0.0, -2.263378], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.50551, -0.19919, 0.404625], "rpy": [0.0, 0.0, -2.263378], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.38, 0.38, 0.02], "pose": {"position": [0.682092, -0.036036, 0.714625], "rpy": [0.0, 0.0, -2.263378], "degrees": true}}
queries:
  - {"name": "cage_05", "start": [-1.0937083391337101, 0.9694501407049714, 2.798940137146625, -0.9696066751297563, -1.4726817130630996, 0.2821121425747315, -1.9519941737966653], "goal": [-1.6902860066958603, -1.7628, 1.3679903235869024, -2.344415912562431, 2.8956979682945425, 2.272969092408425, -0.024065079760673107]}
