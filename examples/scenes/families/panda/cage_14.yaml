# cage problem 14 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.44, 0.44, 0.04], "pose": {"position": [0.682467, 0.008202, 0.089701], "rpy": [0.0, 0.0, -0.562269], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.854128, 0.176526, 0.409701], "rpy": [0.0, 0.0, -0.562269], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.850791, -0.163458, 0.409701], "rpy": [0.0, 0.0, -0.562269], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.514144, 0.179862, 0.409701], "rpy": [0.0, 0.0, -0.562269], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.510807, -0.160121, 0.409701], "rpy": [0.0, 0.0, -0.562269], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.38, 0.38, 0.02], "pose": {"position": [0.682467, 0.008202, 0.719701], "rpy": [0.0, 0.0, -0.562269], "degrees": true}}
queries:
  - {"name": "cage_14", "start": [2.2474636214922605, -0.12939294957874511, -1.7612885651634602, -0.6034374004268918, -0.2140474229482688, 0.6390839430505405, 1.8787286580156], "goal": [1.59359131484079, -1.7628, -1.3509878604010466, -2.4907379261562137, -2.8816230986512457, 2.1728492267598623, -0.9803910609334491]}
