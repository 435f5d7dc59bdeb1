# table_pick problem 4 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.667653, -0.005765, 0.297515], "rpy": [0.0, 0.0, -2.958177], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.03, "length": 0.14, "pose": {"position": [0.735814, -0.017167, 0.387515], "rpy": [0.0, 0.0, -2.958177], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.03, "length": 0.14, "pose": {"position": [0.697534, -0.22668, 0.387515], "rpy": [0.0, 0.0, -2.958177], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.03, "length": 0.14, "pose": {"position": [0.638284, 0.176428, 0.387515], "rpy": [0.0, 0.0, -2.958177], "degrees": true}}
queries:
  - {"name": "table_pick_04", "start": [-0.04066685808719474, 0.16059280742802065, -0.47845569818392986, -0.9905754620427006, 0.08131377881855181, 1.1346626946512686, -1.987955775823662], "goal": [1.4379535413414355, -0.785119304844532, -1.3418435715772143, -2.2631446000456856, -2.8577193806750345, 2.4878657733735854, 1.9771019833538033]}
