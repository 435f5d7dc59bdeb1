# window problem 14 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.416354, 0.2429, 0.409338], "rpy": [0.0, 0.0, -1.796979], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.400826, -0.252061, 0.409338], "rpy": [0.0, 0.0, -1.796979], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.176374, 0.284912], "pose": {"position": [0.40859, -0.004581, 0.144777], "rpy": [0.0, 0.0, -1.796979], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.176374, 0.352749], "pose": {"position": [0.40859, -0.004581, 0.639982], "rpy": [0.0, 0.0, -1.796979], "degrees": true}}
queries:
  - {"name": "window_14", "start": [-0.5348696188857334, -0.10628811917941854, 0.8879802947642866, -0.6636330497827199, -0.8999576681362456, 3.5340087099430493], "goal": [-0.06887315036725167, 0.46861833203276454, 0.282879325456458, -0.05491133632463686, -0.7522501556155052, 0.6944880968113548]}
