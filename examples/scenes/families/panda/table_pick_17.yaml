# table_pick problem 17 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.61908, -0.019865, 0.289227], "rpy": [0.0, 0.0, -3.494997], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.03, "length": 0.14, "pose": {"position": [0.546289, -0.029404, 0.379227], "rpy": [0.0, 0.0, -3.494997], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.03, "length": 0.14, "pose": {"position": [0.663623, -0.288722, 0.379227], "rpy": [0.0, 0.0, -3.494997], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.03, "length": 0.14, "pose": {"position": [0.661803, 0.135952, 0.379227], "rpy": [0.0, 0.0, -3.494997], "degrees": true}}
queries:
  - {"name": "table_pick_17", "start": [-1.1969901752487797, -0.8759441119514276, 0.8204175570439126, -1.7286508382540613, 0.6662572377028609, 1.141040018771819, 1.2428130793714578], "goal": [-2.1753092132013436, 1.3214096346537108, 1.9712291110928284, -2.853993271126035, -2.8257805955573603, 2.372077847077321, 2.4091135668867913]}
