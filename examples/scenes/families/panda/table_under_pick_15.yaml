# table_under_pick problem 15 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.818879, -0.068098, 0.591839], "rpy": [0.0, 0.0, -4.240437], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.051605, 0.365882, 0.281839], "rpy": [0.0, 0.0, -4.240437], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.04, 0.04, 0.58], "pose": {"position": [0.985057, -0.531654, 0.281839], "rpy": [0.0, 0.0, -4.240437], "degrees": true}}
queries:
  - {"name": "table_under_pick_15", "start": [-0.9948297605896563, -0.016698646898391695, 0.7667712912735808, -0.9117578051672042, 0.014792817091283918, 0.8997849447790134, -0.92788033412429], "goal": [0.13986092036998027, 0.2620880219139048, 0.02350882665248246, -2.3958968668805967, -2.875910276378238, 2.03848073048729, -0.3405842231177256]}
