# table_pick problem 9 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.631717, 0.094191, 0.288112], "rpy": [0.0, 0.0, 7.297149], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.03, "length": 0.14, "pose": {"position": [0.683281, 0.053142, 0.378112], "rpy": [0.0, 0.0, 7.297149], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.03, "length": 0.14, "pose": {"position": [0.673981, -0.103292, 0.378112], "rpy": [0.0, 0.0, 7.297149], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.03, "length": 0.14, "pose": {"position": [0.58232, 0.302653, 0.378112], "rpy": [0.0, 0.0, 7.297149], "degrees": true}}
queries:
  - {"name": "table_pick_09", "start": [2.371978431717637, -0.7040362056645276, -0.9694032764746654, -1.5115616594438133, -0.6253518581898598, 1.1475541409969072, -1.1762475113586621], "goal": [1.7202297057004945, 1.4663020787387133, -1.794272825395048, -2.4807513548685445, 2.8594423196231613, 2.234471603783227, 2.8973]}
