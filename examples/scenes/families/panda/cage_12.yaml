# cage problem 12 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.44, 0.44, 0.04], "pose": {"position": [0.728191, -0.015742, 0.09291], "rpy": [0.0, 0.0, -1.859656], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.903618, 0.148651, 0.41291], "rpy": [0.0, 0.0, -1.859656], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.892584, -0.19117, 0.41291], "rpy": [0.0, 0.0, -1.859656], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.563797, 0.159685, 0.41291], "rpy": [0.0, 0.0, -1.859656], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.552763, -0.180136, 0.41291], "rpy": [0.0, 0.0, -1.859656], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.38, 0.38, 0.02], "pose": {"position": [0.728191, -0.015742, 0.72291], "rpy": [0.0, 0.0, -1.859656], "degrees": true}}
queries:
  - {"name": "cage_12", "start": [1.1373300653075282, -0.04280253585894884, -1.139923160538926, -0.8966607134440748, -0.050489693307843926, 0.8794010166142561, -0.7381154968388924], "goal": [1.3978386895893626, 1.6668045098359154, -1.7790890002385211, -2.1014595838639747, 2.8381204349235816, 2.445511305155995, -0.8920621425524659]}
