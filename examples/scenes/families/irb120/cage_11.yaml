# cage problem 11 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.29848, 0.29848, 0.027135], "pose": {"position": [0.460451, 0.058042, 0.062417], "rpy": [0.0, 0.0, 5.413918], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.564378, 0.183729, 0.279493], "rpy": [0.0, 0.0, 5.413918], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.586139, -0.045885, 0.279493], "rpy": [0.0, 0.0, 5.413918], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.334764, 0.161968, 0.279493], "rpy": [0.0, 0.0, 5.413918], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.356525, -0.067646, 0.279493], "rpy": [0.0, 0.0, 5.413918], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.257778, 0.257778, 0.02], "pose": {"position": [0.460451, 0.058042, 0.489785], "rpy": [0.0, 0.0, 5.413918], "degrees": true}}
queries:
  - {"name": "cage_11", "start": [0.590788743427213, -0.08462808853177613, 0.13319855257509794, 1.5464620654689643e-16, 1.5222258627515746, 2.4279595445363746], "goal": [0.050184033700898946, 0.58874756242939, 0.526014842155533, -0.04934215023101561, -1.1152437328458555, -5.924002976815166]}
