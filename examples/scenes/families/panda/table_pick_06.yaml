# table_pick problem 6 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.662131, 0.000889, 0.291291], "rpy": [0.0, 0.0, -1.373249], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.03, "length": 0.14, "pose": {"position": [0.674909, 0.006751, 0.381291], "rpy": [0.0, 0.0, -1.373249], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.03, "length": 0.14, "pose": {"position": [0.565972, -0.182024, 0.381291], "rpy": [0.0, 0.0, -1.373249], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.03, "length": 0.14, "pose": {"position": [0.58993, 0.196216, 0.381291], "rpy": [0.0, 0.0, -1.373249], "degrees": true}}
queries:
  - {"name": "table_pick_06", "start": [0.8912581572756721, 0.9403186770825398, -2.0814730354317463, -1.1401249980562285, 1.086332150708517, 0.9211973939657023, -0.531531177638519], "goal": [-1.701942624754154, 1.2965685833470675, 1.7891404226629295, -2.5226466957506832, -2.8926530850746173, 2.2792574063762587, 2.8973]}
