# table_pick problem 7 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.639987, 0.027146, 0.295186], "rpy": [0.0, 0.0, 0.969299], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.03, "length": 0.14, "pose": {"position": [0.561685, 0.046353, 0.385186], "rpy": [0.0, 0.0, 0.969299], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.03, "length": 0.14, "pose": {"position": [0.682637, -0.151783, 0.385186], "rpy": [0.0, 0.0, 0.969299], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.03, "length": 0.14, "pose": {"position": [0.659048, 0.26737, 0.385186], "rpy": [0.0, 0.0, 0.969299], "degrees": true}}
queries:
  - {"name": "table_pick_07", "start": [-1.572090243953352, 1.0327922163762118, 2.46345921029447, -1.406039828653048, -0.9371505469635022, 0.7321753196650606, 1.332531733060747], "goal": [1.087992258371985, -1.133644756386248, -0.9913489166880385, -2.8031792729019416, -2.6975627946084972, 2.332566912872779, 1.8794688937203388]}
