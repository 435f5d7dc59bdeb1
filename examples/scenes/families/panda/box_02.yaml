# box problem 2 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.32, 0.32, 0.02], "pose": {"position": [0.574795, 0.016685, 0.020735], "rpy": [0.0, 0.0, 1.167904], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.414828, 0.013424, 0.120735], "rpy": [0.0, 0.0, 1.167904], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.734761, 0.019946, 0.120735], "rpy": [0.0, 0.0, 1.167904], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.571533, 0.176652, 0.120735], "rpy": [0.0, 0.0, 1.167904], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.578056, -0.143282, 0.120735], "rpy": [0.0, 0.0, 1.167904], "degrees": true}}
queries:
  - {"name": "box_02", "start": [0.3128347550217068, 1.3633382785764945, -2.042016207948412, -1.6523296354934072, 1.3006248635262971, 1.1307421699754614, 2.705098467213323], "goal": [-0.45908831093209457, 0.49844009411657936, 0.5619731148026196, -2.014665833877899, -0.3901230925030509, 2.40762142293615, -2.067294326662844]}
