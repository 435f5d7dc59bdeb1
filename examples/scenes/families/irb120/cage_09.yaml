# cage problem 9 for the irb120 (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "irb120"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.29848, 0.29848, 0.027135], "pose": {"position": [0.485112, -0.025016, 0.069596], "rpy": [0.0, 0.0, -2.550317], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.605451, 0.08506, 0.286672], "rpy": [0.0, 0.0, -2.550317], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.595188, -0.145355, 0.286672], "rpy": [0.0, 0.0, -2.550317], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.375036, 0.095323, 0.286672], "rpy": [0.0, 0.0, -2.550317], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.407018], "pose": {"position": [0.364773, -0.135092, 0.286672], "rpy": [0.0, 0.0, -2.550317], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.257778, 0.257778, 0.02], "pose": {"position": [0.485112, -0.025016, 0.496964], "rpy": [0.0, 0.0, -2.550317], "degrees": true}}
queries:
  - {"name": "cage_09", "start": [-0.2741867804626369, -0.023025549290372503, 0.0888931736344196, 1.121695291802328e-16, 1.5049287024508493, 2.3436265184016385], "goal": [-0.037882707163974204, 0.7073381897127166, 0.48325760887849645, 0.007138461860379075, -1.1906045787397355, 3.066707957674486]}
