# table_pick problem 0 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.663482, 0.021971, 0.297403], "rpy": [0.0, 0.0, 1.706172], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.03, "length": 0.14, "pose": {"position": [0.672858, -0.014601, 0.387403], "rpy": [0.0, 0.0, 1.706172], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.03, "length": 0.14, "pose": {"position": [0.575028, -0.133211, 0.387403], "rpy": [0.0, 0.0, 1.706172], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.03, "length": 0.14, "pose": {"position": [0.693178, 0.309896, 0.387403], "rpy": [0.0, 0.0, 1.706172], "degrees": true}}
queries:
  - {"name": "table_pick_00", "start": [1.2098926496363833, 0.2489718206744225, -1.2034807504801113, -1.1140817716015547, 0.2478315717764469, 1.2153746346862708, 0.6767012694219379], "goal": [-1.527775498429581, -1.492669944507962, 1.3554544306496847, -2.4889795494615248, 2.871548608675868, 2.2190681058796224, 1.4239109505991776]}
