# cage problem 15 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.29848, 0.29848, 0.027135], "pose": {"position": [0.495043, -0.010581, 0.067486], "rpy": [0.0, 0.0, 0.766878], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.608811, 0.106274, 0.284562], "rpy": [0.0, 0.0, 0.766878], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.611898, -0.124348, 0.284562], "rpy": [0.0, 0.0, 0.766878], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.378188, 0.103187, 0.284562], "rpy": [0.0, 0.0, 0.766878], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.381275, -0.127435, 0.284562], "rpy": [0.0, 0.0, 0.766878], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.257778, 0.257778, 0.02], "pose": {"position": [0.495043, -0.010581, 0.494855], "rpy": [0.0, 0.0, 0.766878], "degrees": true}}
queries:
  - {"name": "cage_15", "start": [-0.43432106138968857, -0.019101438134549963, 0.05449162229295867, -2.0800631678142135e-16, 1.5354061426364878, -1.9538130261350843], "goal": [-0.113571356807267, 0.7195865990335867, 0.3768342892448986, -0.14251371834287146, -1.100549075007562, -3.703778406151722]}
