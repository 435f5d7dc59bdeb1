# box problem 5 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.32, 0.32, 0.02], "pose": {"position": [0.549012, -0.097255, 0.022758], "rpy": [0.0, 0.0, -7.173069], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.390264, -0.077276, 0.122758], "rpy": [0.0, 0.0, -7.173069], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.70776, -0.117234, 0.122758], "rpy": [0.0, 0.0, -7.173069], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.56899, 0.061493, 0.122758], "rpy": [0.0, 0.0, -7.173069], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.529033, -0.256003, 0.122758], "rpy": [0.0, 0.0, -7.173069], "degrees": true}}
queries:
  - {"name": "box_05", "start": [-0.09517313431754928, 0.37292835318791057, -1.0828044406491764, -1.4685543064466169, 0.32860451390249523, 1.6457497112246773, 1.927829173704337], "goal": [-2.344731099752542, -0.6868292277877697, 2.1283083934707587, -2.1323306534180335, 0.8466579861276612, 2.3402105884905953, -0.48909315113732454]}
