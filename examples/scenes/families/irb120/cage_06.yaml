# cage problem 6 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.29848, 0.29848, 0.027135], "pose": {"position": [0.469133, -0.027932, 0.071343], "rpy": [0.0, 0.0, -3.728644], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.591711, 0.079646, 0.288419], "rpy": [0.0, 0.0, -3.728644], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.576712, -0.150509, 0.288419], "rpy": [0.0, 0.0, -3.728644], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.361555, 0.094645, 0.288419], "rpy": [0.0, 0.0, -3.728644], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.346556, -0.13551, 0.288419], "rpy": [0.0, 0.0, -3.728644], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.257778, 0.257778, 0.02], "pose": {"position": [0.469133, -0.027932, 0.498712], "rpy": [0.0, 0.0, -3.728644], "degrees": true}}
queries:
  - {"name": "cage_06", "start": [-0.16853933214420774, -0.13936731291615112, 0.24495027620700255, 2.7532951865161087e-16, 1.4652133635040452, 0.896559710983284], "goal": [0.010073128132468544, 0.680856513236357, 0.507874131880978, 0.08096532972566223, -1.1898644758761867, -6.460556998182795]}
