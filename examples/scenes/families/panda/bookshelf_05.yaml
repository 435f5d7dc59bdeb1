# bookshelf problem 5 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.745161, 0.076888, 0.140471], "rpy": [0.0, 0.0, 5.779877], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.745161, 0.076888, 0.440471], "rpy": [0.0, 0.0, 5.779877], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.745161, 0.076888, 0.740471], "rpy": [0.0, 0.0, 5.779877], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.745161, 0.076888, 1.040471], "rpy": [0.0, 0.0, 5.779877], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.703871, 0.484803, 0.590471], "rpy": [0.0, 0.0, 5.779877], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.786451, -0.331028, 0.590471], "rpy": [0.0, 0.0, 5.779877], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.8, 0.92], "pose": {"position": [0.904347, 0.093001, 0.590471], "rpy": [0.0, 0.0, 5.779877], "degrees": true}}
queries:
  - {"name": "bookshelf_05", "start": [-1.3919005203238763, -0.08400294450355981, 1.7337146067956666, -1.3058447219100937, -0.740773454151275, 2.7806341075743886, 2.2006044322594955], "goal": [-1.2349483951343032, -1.0410375350197891, 1.3292165798482594, -1.8778879920886318, 2.2839598759761723, 2.984350054178896, -0.11615202415916281]}
