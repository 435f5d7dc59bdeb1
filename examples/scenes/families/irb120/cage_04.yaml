# cage problem 4 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.29848, 0.29848, 0.027135], "pose": {"position": [0.481351, -0.022717, 0.0579], "rpy": [0.0, 0.0, -1.083023], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.598832, 0.090404, 0.274976], "rpy": [0.0, 0.0, -1.083023], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.594472, -0.140198, 0.274976], "rpy": [0.0, 0.0, -1.083023], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.36823, 0.094764, 0.274976], "rpy": [0.0, 0.0, -1.083023], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.36387, -0.135839, 0.274976], "rpy": [0.0, 0.0, -1.083023], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.257778, 0.257778, 0.02], "pose": {"position": [0.481351, -0.022717, 0.485269], "rpy": [0.0, 0.0, -1.083023], "degrees": true}}
queries:
  - {"name": "cage_04", "start": [-0.4984866093749783, -0.06404432377325471, 0.22512632687935916, -8.74193182586578e-14, 1.4097143236887102, -5.914075200513006], "goal": [-0.05240935596099749, 0.5849568887594633, 0.4437251284640803, -0.039110113724009625, -1.0290200629568012, 2.4508791054774446]}
