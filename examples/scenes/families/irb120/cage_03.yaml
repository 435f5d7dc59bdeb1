# cage problem 3 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.29848, 0.29848, 0.027135], "pose": {"position": [0.461177, -0.07748, 0.076922], "rpy": [0.0, 0.0, -7.527757], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.590613, 0.021739, 0.293998], "rpy": [0.0, 0.0, -7.527757], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.560397, -0.206916, 0.293998], "rpy": [0.0, 0.0, -7.527757], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.361957, 0.051955, 0.293998], "rpy": [0.0, 0.0, -7.527757], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.331742, -0.1767, 0.293998], "rpy": [0.0, 0.0, -7.527757], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.257778, 0.257778, 0.02], "pose": {"position": [0.461177, -0.07748, 0.50429], "rpy": [0.0, 0.0, -7.527757], "degrees": true}}
queries:
  - {"name": "cage_03", "start": [-0.45044629183159723, -0.21111078753458687, 0.25360563135994163, 1.5124141467859792e-15, 1.52830148296954, -1.7667367954189743], "goal": [-0.2477973506477436, 0.5789514892729369, 0.45426862825456027, -0.13531292611612186, -1.0372501799452134, -3.0703722400486986]}
