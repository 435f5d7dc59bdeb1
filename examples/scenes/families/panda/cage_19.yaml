# cage problem 19 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.44, 0.44, 0.04], "pose": {"position": [0.714517, -0.010828, 0.094093], "rpy": [0.0, 0.0, -1.560626], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.889083, 0.154479, 0.414093], "rpy": [0.0, 0.0, -1.560626], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.879824, -0.185395, 0.414093], "rpy": [0.0, 0.0, -1.560626], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.549209, 0.163739, 0.414093], "rpy": [0.0, 0.0, -1.560626], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.53995, -0.176135, 0.414093], "rpy": [0.0, 0.0, -1.560626], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.38, 0.38, 0.02], "pose": {"position": [0.714517, -0.010828, 0.724093], "rpy": [0.0, 0.0, -1.560626], "degrees": true}}
queries:
  - {"name": "cage_19", "start": [0.8563405429306485, 0.26496392614217257, -1.414044629425463, -0.6234711452962455, 0.4090577962367969, 0.7080129242463329, -1.8222488597208], "goal": [-1.5656868860453117, 1.6592945819240508, 1.7478958633910906, -2.3034722408522126, -2.892914989590446, 2.360583964354625, -0.2483360361643885]}
