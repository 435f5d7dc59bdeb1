# table_pick problem 10 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.453133, 0.044492, 0.18467], "rpy": [0.0, 0.0, 3.143363], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.436929, 0.060325, 0.245723], "rpy": [0.0, 0.0, 3.143363], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.433726, -0.091747, 0.245723], "rpy": [0.0, 0.0, 3.143363], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.418684, 0.220935, 0.245723], "rpy": [0.0, 0.0, 3.143363], "degrees": true}}
queries:
  - {"name": "table_pick_10", "start": [0.4418570949789736, 0.39363958031965807, -0.1740421040324234, -1.2903636391000967e-16, 1.3511988505076618, 3.350192674088464], "goal": [0.15990863706299685, 0.4571441236559483, 0.6906213795559223, 0.11511618743487653, -1.1502458390579786, -2.6931975751869204]}
