# cage problem 18 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.44, 0.44, 0.04], "pose": {"position": [0.683086, -0.037783, 0.096803], "rpy": [0.0, 0.0, -4.084082], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.864761, 0.119677, 0.416803], "rpy": [0.0, 0.0, -4.084082], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.840547, -0.219459, 0.416803], "rpy": [0.0, 0.0, -4.084082], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.525625, 0.143892, 0.416803], "rpy": [0.0, 0.0, -4.084082], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.50141, -0.195244, 0.416803], "rpy": [0.0, 0.0, -4.084082], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.38, 0.38, 0.02], "pose": {"position": [0.683086, -0.037783, 0.726803], "rpy": [0.0, 0.0, -4.084082], "degrees": true}}
queries:
  - {"name": "cage_18", "start": [-2.1688118270471946, -0.10920428267739482, 2.0312918815321863, -0.7416801324094568, 0.13718758479995088, 0.7950844075634953, 2.2903842912023085], "goal": [-1.6381397562651394, -1.0016146116185405, 1.3745891234704204, -2.3324909997785155, 2.8631948384667223, 2.363658991411387, 2.23846287299853]}
