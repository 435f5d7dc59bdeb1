# window problem 12 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "wall_left", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.429296, 0.2475, 0.405088], "rpy": [0.0, 0.0, -1.344317], "degrees": true}}
  - {"type": "box", "name": "wall_right", "size": [0.02, 0.31883, 0.814035], "pose": {"position": [0.417678, -0.247569, 0.405088], "rpy": [0.0, 0.0, -1.344317], "degrees": true}}
  - {"type": "box", "name": "wall_below", "size": [0.02, 0.176374, 0.284912], "pose": {"position": [0.423487, -3.5e-05, 0.140526], "rpy": [0.0, 0.0, -1.344317], "degrees": true}}
  - {"type": "box", "name": "wall_above", "size": [0.02, 0.176374, 0.352749], "pose": {"position": [0.423487, -3.5e-05, 0.635731], "rpy": [0.0, 0.0, -1.344317], "degrees": true}}
queries:
  - {"name": "window_12", "start": [0.352542671374501, -0.16057731222720512, 1.1633205925375756, -2.703591277043939, 1.0467273224664975, 5.5394692015118885], "goal": [0.008446729514805195, 0.4633726864936723, 0.27843853089836107, 0.047210562386511126, -0.7423665439964008, 3.8182984181944986]}
