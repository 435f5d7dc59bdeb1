# bookshelf problem 11 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.495286, 0.049099, 0.102614], "rpy": [0.0, 0.0, 4.439249], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.495286, 0.049099, 0.306123], "rpy": [0.0, 0.0, 4.439249], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.495286, 0.049099, 0.509632], "rpy": [0.0, 0.0, 4.439249], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.203509, 0.54269, 0.02], "pose": {"position": [0.495286, 0.049099, 0.713141], "rpy": [0.0, 0.0, 4.439249], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.473758, 0.326393, 0.407878], "rpy": [0.0, 0.0, 4.439249], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.203509, 0.02, 0.624094], "pose": {"position": [0.516813, -0.228195, 0.407878], "rpy": [0.0, 0.0, 4.439249], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.54269, 0.624094], "pose": {"position": [0.603498, 0.0575, 0.407878], "rpy": [0.0, 0.0, 4.439249], "degrees": true}}
queries:
  - {"name": "bookshelf_11", "start": [0.27656514176131686, 0.8049047959410764, 0.4583582035897519, 0.20861036801387572, -1.2695302890507616, -3.27276622171672], "goal": [0.03203760940909246, 0.23508335525765556, 0.38240833044003697, -0.0783776889953956, -0.6189438880773787, 2.3485388072496005]}
