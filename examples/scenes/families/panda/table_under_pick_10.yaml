# table_under_pick problem 10 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.832353, -0.059389, 0.592195], "rpy": [0.0, 0.0, -4.184252], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.064654, 0.374819, 0.282195], "rpy": [0.0, 0.0, -4.184252], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.04, 0.04, 0.58], "pose": {"position": [0.998986, -0.522782, 0.282195], "rpy": [0.0, 0.0, -4.184252], "degrees": true}}
queries:
  - {"name": "table_under_pick_10", "start": [-2.612184506732345, -0.28860170037025823, 2.4249415426804846, -0.5520472655015177, 0.2662606783725127, 0.7902104214729946, -0.8052834188944462], "goal": [1.4975308684166728, 1.289159524769453, -1.381279108192381, -2.3156831254135963, -2.865994702791727, 2.377278020437332, -2.5074884443797028]}
