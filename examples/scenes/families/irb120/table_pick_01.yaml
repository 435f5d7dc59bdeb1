# table_pick problem 1 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.339181, 0.678363, 0.027135], "pose": {"position": [0.422368, -0.041586, 0.186257], "rpy": [0.0, 0.0, -6.215427], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.405153, -0.051608, 0.24731], "rpy": [0.0, 0.0, -6.215427], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.40687, -0.171887, 0.24731], "rpy": [0.0, 0.0, -6.215427], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.020351, "length": 0.094971, "pose": {"position": [0.386637, 0.083454, 0.24731], "rpy": [0.0, 0.0, -6.215427], "degrees": true}}
queries:
  - {"name": "table_pick_01", "start": [0.315970945014325, 0.2654532114668446, 0.15976476553363583, -2.5180022808763937e-13, 1.1455783497942567, -0.0788600863922304], "goal": [-0.15209879844007343, 0.33794586064764026, 0.8669034658755402, -0.04670780979017872, -1.2052137942045353, -3.62070857371494]}
