# table_pick problem 8 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.661316, 0.053549, 0.279794], "rpy": [0.0, 0.0, 3.457878], "degrees": true}}
  - {"type": "cylinder", "name": "can_0", "radius": 0.03, "length": 0.14, "pose": {"position": [0.584469, 0.041808, 0.369794], "rpy": [0.0, 0.0, 3.457878], "degrees": true}}
  - {"type": "cylinder", "name": "can_1", "radius": 0.03, "length": 0.14, "pose": {"position": [0.650395, -0.232068, 0.369794], "rpy": [0.0, 0.0, 3.457878], "degrees": true}}
  - {"type": "cylinder", "name": "can_2", "radius": 0.03, "length": 0.14, "pose": {"position": [0.647623, 0.334683, 0.369794], "rpy": [0.0, 0.0, 3.457878], "degrees": true}}
queries:
  - {"name": "table_pick_08", "start": [-0.4960944662326104, 0.3689357494897478, 1.7556187848518285, -0.9082209346203364, -0.4718887087347798, 0.8943743181211038, -0.14310323101058728], "goal": [1.8952977603358767, 1.7628, -1.818296528397955, -2.752975809731476, 2.7820722061425514, 2.1983622911637295, 1.3054266776885557]}
