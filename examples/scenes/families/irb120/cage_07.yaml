# cage problem 7 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.29848, 0.29848, 0.027135], "pose": {"position": [0.482905, 0.047148, 0.058298], "rpy": [0.0, 0.0, 4.421004], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.588994, 0.171016, 0.275374], "rpy": [0.0, 0.0, 4.421004], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.606773, -0.058941, 0.275374], "rpy": [0.0, 0.0, 4.421004], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.359037, 0.153237, 0.275374], "rpy": [0.0, 0.0, 4.421004], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.376816, -0.07672, 0.275374], "rpy": [0.0, 0.0, 4.421004], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.257778, 0.257778, 0.02], "pose": {"position": [0.482905, 0.047148, 0.485666], "rpy": [0.0, 0.0, 4.421004], "degrees": true}}
queries:
  - {"name": "cage_07", "start": [-0.34246628646252053, -0.019533971261477896, 0.11765846489320222, -1.5254737636324726e-16, 1.472671833163172, -2.4125660136130347], "goal": [0.08394820230549678, 0.7892500430284036, 0.3689712571394947, 0.007408757127954764, -1.1582313813369198, 2.1994012552116]}
