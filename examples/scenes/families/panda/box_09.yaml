# box problem 9 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.32, 0.32, 0.02], "pose": {"position": [0.523173, -0.003774, 0.013357], "rpy": [0.0, 0.0, 1.626202], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.363238, -0.008315, 0.113357], "rpy": [0.0, 0.0, 1.626202], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.683109, 0.000766, 0.113357], "rpy": [0.0, 0.0, 1.626202], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.518633, 0.156161, 0.113357], "rpy": [0.0, 0.0, 1.626202], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.527714, -0.16371, 0.113357], "rpy": [0.0, 0.0, 1.626202], "degrees": true}}
queries:
  - {"name": "box_09", "start": [-0.1996573952497163, 0.4419390185079772, -0.8836804895045911, -1.4850594893312226, 0.34369511491149757, 1.7649017500782527, -2.114618989377713], "goal": [-1.3701000718450735, 1.1743714814911315, 1.4397387842454175, -2.188695815430037, -1.3091581361984328, 1.8985833285190563, -2.1865362299634796]}
