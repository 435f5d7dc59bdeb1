# cage problem 0 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "floor", "size": [0.44, 0.44, 0.04], "pose": {"position": [0.717371, 0.066334, 0.092675], "rpy": [0.0, 0.0, 6.319564], "degrees": true}}
  - {"type": "box", "name": "post_0", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.867626, 0.254014, 0.412675], "rpy": [0.0, 0.0, 6.319564], "degrees": true}}
  - {"type": "box", "name": "post_1", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.905051, -0.08392, 0.412675], "rpy": [0.0, 0.0, 6.319564], "degrees": true}}
  - {"type": "box", "name": "post_2", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.529692, 0.216589, 0.412675], "rpy": [0.0, 0.0, 6.319564], "degrees": true}}
  - {"type": "box", "name": "post_3", "size": [0.02, 0.02, 0.6], "pose": {"position": [0.567117, -0.121345, 0.412675], "rpy": [0.0, 0.0, 6.319564], "degrees": true}}
  - {"type": "box", "name": "roof", "size": [0.38, 0.38, 0.02], "pose": {"position": [0.717371, 0.066334, 0.722675], "rpy": [0.0, 0.0, 6.319564], "degrees": true}}
queries:
  - {"name": "cage_00", "start": [-2.7374032422020385, -0.35396564482945997, 2.6502856934837977, -0.21425973762512446, 0.3172317370721026, 0.5518144530072602, 0.8267912473561007], "goal": [1.7672204745973064, -1.7628, -1.3525757215835243, -2.348939643430114, -2.879875803487801, 2.2601100799865357, 0.021212216950403505]}
