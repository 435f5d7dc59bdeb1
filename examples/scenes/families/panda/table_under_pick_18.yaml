# table_under_pick problem 18 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.834022, -0.088784, 0.587644], "rpy": [0.0, 0.0, -7.873925], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.093783, 0.329575, 0.277644], "rpy": [0.0, 0.0, -7.873925], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.04, 0.04, 0.58], "pose": {"position": [0.970489, -0.56194, 0.277644], "rpy": [0.0, 0.0, -7.873925], "degrees": true}}
queries:
  - {"name": "table_under_pick_18", "start": [-0.3429579758619581, 0.8298714790966117, 2.4621314152777263, -0.838199472380048, -1.3217377891809656, 0.49883584202149356, -1.194931893503991], "goal": [1.6444885225189296, -0.7854283055393679, -1.9541552784160385, -2.2460673430126055, 2.8333799563605653, 2.289538535134204, 1.9322837010631824]}
