# table_pick problem 15 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.629054, 0.098659, 0.273171], "rpy": [0.0, 0.0, 7.945144], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.03, "length": 0.14, "pose": {"position": [0.6588, 0.103555, 0.363171], "rpy": [0.0, 0.0, 7.945144], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.03, "length": 0.14, "pose": {"position": [0.596647, -0.192483, 0.363171], "rpy": [0.0, 0.0, 7.945144], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.03, "length": 0.14, "pose": {"position": [0.505857, 0.368887, 0.363171], "rpy": [0.0, 0.0, 7.945144], "degrees": true}}
queries:
  - {"name": "table_pick_15", "start": [2.7478786779180564, 0.09987335772503776, -2.75234676434648, -1.1558489645940404, 0.04329622707022273, 1.0638004632710987, -2.8910861213537165], "goal": [-1.3375943815414415, -1.6243747050651, 1.3583784731509956, -2.5059714119600853, 2.8540088480928514, 2.2822810294286677, 0.7678076543735083]}
