# table_pick problem 10 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.66798, 0.065587, 0.272229], "rpy": [0.0, 0.0, 3.143363], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.03, "length": 0.14, "pose": {"position": [0.644094, 0.088927, 0.362229], "rpy": [0.0, 0.0, 3.143363], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.03, "length": 0.14, "pose": {"position": [0.639372, -0.135248, 0.362229], "rpy": [0.0, 0.0, 3.143363], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.03, "length": 0.14, "pose": {"position": [0.617198, 0.325689, 0.362229], "rpy": [0.0, 0.0, 3.143363], "degrees": true}}
queries:
  - {"name": "table_pick_10", "start": [-0.5309364937503318, 0.22054833673186813, 0.5386657389959948, -0.8098186063803932, -0.13342233394277261, 1.0039934615295787, 0.33189289729448634], "goal": [-1.2222790698789152, -1.3614290820807584, 1.353531755930007, -2.4852224375038503, 2.891581503650563, 2.502444620952293, -2.8973]}
