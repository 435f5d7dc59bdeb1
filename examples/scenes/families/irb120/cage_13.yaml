# cage problem 13 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.29848, 0.29848, 0.027135], "pose": {"position": [0.462282, -0.037705, 0.074545], "rpy": [0.0, 0.0, -5.791702], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.588652, 0.065391, 0.291621], "rpy": [0.0, 0.0, -5.791702], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.565377, -0.164075, 0.291621], "rpy": [0.0, 0.0, -5.791702], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.359186, 0.088665, 0.291621], "rpy": [0.0, 0.0, -5.791702], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.335911, -0.140801, 0.291621], "rpy": [0.0, 0.0, -5.791702], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.257778, 0.257778, 0.02], "pose": {"position": [0.462282, -0.037705, 0.501913], "rpy": [0.0, 0.0, -5.791702], "degrees": true}}
queries:
  - {"name": "cage_13", "start": [0.2844567112574556, -0.15121709055249408, 0.1940289193653578, -2.509554292956626e-13, 1.527984497982547, 5.7908357531914705], "goal": [-0.12779415765808835, 0.7127262491854424, 0.4395414067994937, -0.029231685066908344, -1.1524263084017148, 3.7251915543922736]}
