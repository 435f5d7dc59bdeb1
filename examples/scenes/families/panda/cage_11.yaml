# cage problem 11 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.44, 0.44, 0.04], "pose": {"position": [0.678769, 0.085561, 0.092011], "rpy": [0.0, 0.0, 5.413918], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.831971, 0.270843, 0.412011], "rpy": [0.0, 0.0, 5.413918], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.86405, -0.067641, 0.412011], "rpy": [0.0, 0.0, 5.413918], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.493488, 0.238764, 0.412011], "rpy": [0.0, 0.0, 5.413918], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.525567, -0.09972, 0.412011], "rpy": [0.0, 0.0, 5.413918], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.38, 0.38, 0.02], "pose": {"position": [0.678769, 0.085561, 0.722011], "rpy": [0.0, 0.0, 5.413918], "degrees": true}}
queries:
  - {"name": "cage_11", "start": [1.2014161228734723, 0.463095641801059, -2.132570557444202, -0.645963530527932, 0.8259983600693698, 0.5400927603277014, -1.7688740472928703], "goal": [1.6375583135859144, 1.6618072360630485, -1.7854647218508395, -2.489583156668928, 2.8823099989795042, 2.1785303146774857, 2.5182572143494277]}
