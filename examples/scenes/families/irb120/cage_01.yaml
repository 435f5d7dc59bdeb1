# cage problem 1 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.29848, 0.29848, 0.027135], "pose": {"position": [0.483266, -0.076215, 0.070877], "rpy": [0.0, 0.0, -7.477345], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.612614, 0.023119, 0.287953], "rpy": [0.0, 0.0, -7.477345], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.5826, -0.205563, 0.287953], "rpy": [0.0, 0.0, -7.477345], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.383932, 0.053133, 0.287953], "rpy": [0.0, 0.0, -7.477345], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.353918, -0.175549, 0.287953], "rpy": [0.0, 0.0, -7.477345], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.257778, 0.257778, 0.02], "pose": {"position": [0.483266, -0.076215, 0.498246], "rpy": [0.0, 0.0, -7.477345], "degrees": true}}
queries:
  - {"name": "cage_01", "start": [-0.17980940288791558, -0.20578253174434857, 0.3223801262139003, 8.221450016816009e-17, 1.4541987323253447, -3.273784368866623], "goal": [-0.2499030349124984, 0.6597219306103107, 0.41937228786636366, -0.13526117111569053, -1.0829034141716118, 3.044054742566583]}
