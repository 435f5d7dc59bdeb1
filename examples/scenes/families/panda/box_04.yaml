# box problem 4 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.32, 0.32, 0.02], "pose": {"position": [0.576002, 0.05272, -0.000859], "rpy": [0.0, 0.0, 4.271729], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.416446, 0.040803, 0.099141], "rpy": [0.0, 0.0, 4.271729], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.735557, 0.064638, 0.099141], "rpy": [0.0, 0.0, 4.271729], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.564084, 0.212276, 0.099141], "rpy": [0.0, 0.0, 4.271729], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.58792, -0.106835, 0.099141], "rpy": [0.0, 0.0, 4.271729], "degrees": true}}
queries:
  - {"name": "box_04", "start": [-1.49139665529668, -0.054865992082062005, 0.8131598570654525, -1.978434755809626, 0.04273620041732918, 1.9404027151417647, 2.474157331181584], "goal": [-2.197414509450933, -0.6049112035611106, 2.3022069146098225, -2.071645215922911, 0.6655455890518506, 2.3864161787211566, -1.618726394996747]}
