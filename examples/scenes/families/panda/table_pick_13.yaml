# table_pick problem 13 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.639105, 0.032047, 0.292772], "rpy": [0.0, 0.0, 1.36631], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.03, "length": 0.14, "pose": {"position": [0.561235, 0.025939, 0.382772], "rpy": [0.0, 0.0, 1.36631], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.03, "length": 0.14, "pose": {"position": [0.579789, -0.174869, 0.382772], "rpy": [0.0, 0.0, 1.36631], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.03, "length": 0.14, "pose": {"position": [0.702592, 0.252318, 0.382772], "rpy": [0.0, 0.0, 1.36631], "degrees": true}}
queries:
  - {"name": "table_pick_13", "start": [-1.7249098495856559, 0.3818575334479784, 2.0873493727619508, -1.370836848352403, -0.3554290526736043, 1.1974857290398522, -0.431188313223899], "goal": [1.018712323113899, -1.0893098088470445, -1.059911665388455, -2.7819706038281615, -2.848735290646716, 2.4229200435163043, -0.10597493695967254]}
