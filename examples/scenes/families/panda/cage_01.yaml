# cage problem 1 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.44, 0.44, 0.04], "pose": {"position": [0.712401, -0.112351, 0.104483], "rpy": [0.0, 0.0, -7.477345], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.903078, 0.03408, 0.424483], "rpy": [0.0, 0.0, -7.477345], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.858832, -0.303029, 0.424483], "rpy": [0.0, 0.0, -7.477345], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.565969, 0.078326, 0.424483], "rpy": [0.0, 0.0, -7.477345], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.521724, -0.258783, 0.424483], "rpy": [0.0, 0.0, -7.477345], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.38, 0.38, 0.02], "pose": {"position": [0.712401, -0.112351, 0.734483], "rpy": [0.0, 0.0, -7.477345], "degrees": true}}
queries:
  - {"name": "cage_01", "start": [0.3144429320298836, 0.8380937524424782, -2.8116438496946596, -0.7757560772200298, 1.7097004702367429, 0.24565323556322724, -0.05500680460872439], "goal": [1.484892651036782, -1.7628, -1.3454934788584978, -2.3288523047281053, -2.844765821062205, 2.316389016359775, -1.1245932066358144]}
