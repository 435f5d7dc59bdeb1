# table_under_pick problem 11 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.867775, 0.093278, 0.58441], "rpy": [0.0, 0.0, 5.759654], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.021605, 0.561078, 0.27441], "rpy": [0.0, 0.0, 5.759654], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.111925, -0.334379, 0.27441], "rpy": [0.0, 0.0, 5.759654], "degrees": true}}
queries:
  - {"name": "table_under_pick_11", "start": [-2.227030671101259, -0.5010567970290455, 1.1882709269915648, -0.550703157550353, 0.9688182977746146, 0.5712415924818474, 1.3774294618401035], "goal": [-1.368168048769477, 1.696806735528332, 1.4214411239768796, -2.0563699431873146, 2.8561842645150866, 2.534180321398072, 2.8973]}
