# table_pick problem 1 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.622629, -0.061304, 0.274569], "rpy": [0.0, 0.0, -6.215427], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.03, "length": 0.14, "pose": {"position": [0.597251, -0.076077, 0.364569], "rpy": [0.0, 0.0, -6.215427], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.03, "length": 0.14, "pose": {"position": [0.599783, -0.253385, 0.364569], "rpy": [0.0, 0.0, -6.215427], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.03, "length": 0.14, "pose": {"position": [0.569957, 0.123023, 0.364569], "rpy": [0.0, 0.0, -6.215427], "degrees": true}}
queries:
  - {"name": "table_pick_01", "start": [2.41382059720243, -0.541390920026441, -1.4949549125978419, -1.1198020350650428, -0.5980210218137908, 1.1497987260186886, -2.091090918930601], "goal": [-1.9936692115723176, 1.5866278925919204, 1.7949477940679444, -2.7010299596051417, -2.8444103210086644, 2.311235201736622, 2.8973]}
