# bookshelf problem 0 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.728406, -0.00187, 0.143078], "rpy": [0.0, 0.0, 1.620627], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.728406, -0.00187, 0.443078], "rpy": [0.0, 0.0, 1.620627], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.728406, -0.00187, 0.743078], "rpy": [0.0, 0.0, 1.620627], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.728406, -0.00187, 1.043078], "rpy": [0.0, 0.0, 1.620627], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.716811, 0.407966, 0.593078], "rpy": [0.0, 0.0, 1.620627], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.740001, -0.411706, 0.593078], "rpy": [0.0, 0.0, 1.620627], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.8, 0.92], "pose": {"position": [0.888342, 0.002655, 0.593078], "rpy": [0.0, 0.0, 1.620627], "degrees": true}}
queries:
  - {"name": "bookshelf_00", "start": [-2.170885987334527, 0.3594712816052844, 2.2607884450071096, -1.5880855517417094, -0.44493769232232666, 2.9296098505510506, -2.1244059365873147], "goal": [1.683747634765102, -1.6386670441243387, -1.0692894837348008, -2.186379097940154, -2.4521759021550773, 2.300795063370248, 0.44524444349333364]}
