# cage problem 17 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.44, 0.44, 0.04], "pose": {"position": [0.681738, 0.105672, 0.11286], "rpy": [0.0, 0.0, 6.580792], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.831135, 0.294034, 0.43286], "rpy": [0.0, 0.0, 6.580792], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.870101, -0.043726, 0.43286], "rpy": [0.0, 0.0, 6.580792], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.493375, 0.255069, 0.43286], "rpy": [0.0, 0.0, 6.580792], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.532341, -0.082691, 0.43286], "rpy": [0.0, 0.0, 6.580792], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.38, 0.38, 0.02], "pose": {"position": [0.681738, 0.105672, 0.74286], "rpy": [0.0, 0.0, 6.580792], "degrees": true}}
queries:
  - {"name": "cage_17", "start": [1.2479087789323424, 0.09504599904825543, -0.9664990830956223, -0.7230491052745208, 0.11124498749210078, 0.7802630206612304, 0.42859605138458584], "goal": [1.8459677026418229, -1.7628, -1.3291011939158461, -2.3241443136519724, -2.880934621075348, 2.210858420529997, 0.947825117667803]}
