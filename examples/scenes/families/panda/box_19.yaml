# box problem 19 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.32, 0.32, 0.02], "pose": {"position": [0.533307, -0.016726, -0.001919], "rpy": [0.0, 0.0, -2.660229], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.37348, -0.0093, 0.098081], "rpy": [0.0, 0.0, -2.660229], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.693135, -0.024152, 0.098081], "rpy": [0.0, 0.0, -2.660229], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.540734, 0.143102, 0.098081], "rpy": [0.0, 0.0, -2.660229], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.525881, -0.176553, 0.098081], "rpy": [0.0, 0.0, -2.660229], "degrees": true}}
queries:
  - {"name": "box_19", "start": [1.121386387909291, -0.5866241512173085, -1.7664184129551437, -1.6717968833176218, -0.5861779994979074, 1.7629987409191858, -1.3041343763111668], "goal": [-0.6186464550338321, 0.38363568821670085, 0.4911732416193015, -2.3619391267144803, -0.400292931213354, 2.671432783242235, 1.6549309076358096]}
