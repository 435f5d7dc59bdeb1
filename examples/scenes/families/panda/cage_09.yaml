# cage problem 9 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.44, 0.44, 0.04], "pose": {"position": [0.715122, -0.036877, 0.102594], "rpy": [0.0, 0.0, -2.550317], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.892518, 0.125391, 0.422594], "rpy": [0.0, 0.0, -2.550317], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.877389, -0.214273, 0.422594], "rpy": [0.0, 0.0, -2.550317], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.552855, 0.140519, 0.422594], "rpy": [0.0, 0.0, -2.550317], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.537726, -0.199144, 0.422594], "rpy": [0.0, 0.0, -2.550317], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.38, 0.38, 0.02], "pose": {"position": [0.715122, -0.036877, 0.732594], "rpy": [0.0, 0.0, -2.550317], "degrees": true}}
queries:
  - {"name": "cage_09", "start": [2.669406002195074, -0.6967567015736406, -0.7650084867464978, -0.7552352858490117, -1.1694005201871136, 0.5038527903750704, 1.6329720832278853], "goal": [-1.535947021500636, -0.9184611274572809, 1.362917521130397, -2.3072943027402704, 2.8892008074384785, 2.4532015595201884, 1.7261196625031625]}
