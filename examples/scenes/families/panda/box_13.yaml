# box problem 13 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "bottom", "size": [0.32, 0.32, 0.02], "pose": {"position": [0.521698, 0.046238, 0.029935], "rpy": [0.0, 0.0, 4.74197], "degrees": true}}
  - {"type": "box", "name": "wall_near", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.362246, 0.033012, 0.129935], "rpy": [0.0, 0.0, 4.74197], "degrees": true}}
  - {"type": "box", "name": "wall_far", "size": [0.02, 0.32, 0.22], "pose": {"position": [0.681151, 0.059465, 0.129935], "rpy": [0.0, 0.0, 4.74197], "degrees": true}}
  - {"type": "box", "name": "wall_left", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.508471, 0.205691, 0.129935], "rpy": [0.0, 0.0, 4.74197], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.32, 0.02, 0.22], "pose": {"position": [0.534925, -0.113214, 0.129935], "rpy": [0.0, 0.0, 4.74197], "degrees": true}}
queries:
  - {"name": "box_13", "start": [-0.6349093857961445, -0.19758560739032013, -0.21839766941705036, -1.8911323083719878, -0.04289162861576229, 1.6980072831744102, 1.7308725646857779], "goal": [1.2741987054433221, 0.46061819123237535, -1.2162903531982303, -2.4055541651383843, 0.7079238294717392, 2.4456987121954583, 0.45885404091318754]}
