# cage problem 3 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.44, 0.44, 0.04], "pose": {"position": [0.679839, -0.114217, 0.113393], "rpy": [0.0, 0.0, -7.527757], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.870645, 0.032047, 0.433393], "rpy": [0.0, 0.0, -7.527757], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.826103, -0.305023, 0.433393], "rpy": [0.0, 0.0, -7.527757], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.533575, 0.076589, 0.433393], "rpy": [0.0, 0.0, -7.527757], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.489033, -0.260481, 0.433393], "rpy": [0.0, 0.0, -7.527757], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.38, 0.38, 0.02], "pose": {"position": [0.679839, -0.114217, 0.743393], "rpy": [0.0, 0.0, -7.527757], "degrees": true}}
queries:
  - {"name": "cage_03", "start": [-0.8533805902147616, 0.5536550812947209, 2.264596596410948, -0.6138880247258575, -1.081694779554947, 0.4756729406082077, 0.3189585173537036], "goal": [-1.7774529021083783, 1.7628, 1.798681503764227, -2.423101514348968, -2.803376419583374, 2.3362343071639726, 0.042889547424839435]}
