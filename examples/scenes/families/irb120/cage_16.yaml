# cage problem 16 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.29848, 0.29848, 0.027135], "pose": {"position": [0.487299, -0.028267, 0.076067], "rpy": [0.0, 0.0, -4.139186], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.610644, 0.07843, 0.293143], "rpy": [0.0, 0.0, -4.139186], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.593996, -0.151612, 0.293143], "rpy": [0.0, 0.0, -4.139186], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.380602, 0.095078, 0.293143], "rpy": [0.0, 0.0, -4.139186], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.363954, -0.134964, 0.293143], "rpy": [0.0, 0.0, -4.139186], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.257778, 0.257778, 0.02], "pose": {"position": [0.487299, -0.028267, 0.503435], "rpy": [0.0, 0.0, -4.139186], "degrees": true}}
queries:
  - {"name": "cage_16", "start": [-0.3823975279914656, -0.06890448181053367, 0.17623853768118958, 2.0564074892266586e-16, 1.4634622709242406, 1.8696704286313433], "goal": [0.018805715398087352, 0.6622141214576085, 0.4877935087778767, 0.09969453963250773, -1.1518604950896432, -5.7846977174207845]}
