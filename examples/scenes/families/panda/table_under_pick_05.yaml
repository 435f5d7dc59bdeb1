# table_under_pick problem 5 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.826274, -0.027861, 0.595123], "rpy": [0.0, 0.0, -1.871865], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.040866, 0.415366, 0.285123], "rpy": [0.0, 0.0, -1.871865], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.011468, -0.484154, 0.285123], "rpy": [0.0, 0.0, -1.871865], "degrees": true}}
queries:
  - {"name": "table_under_pick_05", "start": [-0.17042059432108084, 0.6687104275866333, 2.2520905466403427, -0.5117502671895238, -1.480102986398255, 0.5047147699539851, 0.230204757814312], "goal": [-1.5795099907740369, 1.1458622054795224, 1.3612325262311447, -2.339197558375928, 2.864281434170733, 2.331456477914378, 0.9204066070731843]}
