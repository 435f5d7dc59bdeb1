# bookshelf problem 2 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "board_0", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.725129, -0.082602, 0.148592], "rpy": [0.0, 0.0, -6.801967], "degrees": true}}
  - {"type": "box", "name": "board_1", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.725129, -0.082602, 0.448592], "rpy": [0.0, 0.0, -6.801967], "degrees": true}}
  - {"type": "box", "name": "board_2", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.725129, -0.082602, 0.748592], "rpy": [0.0, 0.0, -6.801967], "degrees": true}}
  - {"type": "box", "name": "board_3", "size": [0.3, 0.8, 0.02], "pose": {"position": [0.725129, -0.082602, 1.048592], "rpy": [0.0, 0.0, -6.801967], "degrees": true}}
  - {"type": "box", "name": "side_left", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.773688, 0.324512, 0.598592], "rpy": [0.0, 0.0, -6.801967], "degrees": true}}
  - {"type": "box", "name": "side_right", "size": [0.3, 0.02, 0.92], "pose": {"position": [0.676569, -0.489716, 0.598592], "rpy": [0.0, 0.0, -6.801967], "degrees": true}}
  - {"type": "box", "name": "back", "size": [0.02, 0.8, 0.92], "pose": {"position": [0.884003, -0.101552, 0.598592], "rpy": [0.0, 0.0, -6.801967], "degrees": true}}
queries:
  - {"name": "bookshelf_02", "start": [-0.8013145994540568, 0.22726923521357875, 0.3680632805135986, -2.296992859765951, 2.7421170069896994, 2.1907648828132884, 2.0261460487290863], "goal": [1.4946454528532322, -0.5732427466932631, -1.2903692198895675, -1.165538596677705, -0.7214580807104795, 2.651540179433985, -2.444232147189862]}
