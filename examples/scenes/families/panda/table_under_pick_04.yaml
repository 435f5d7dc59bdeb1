# table_under_pick problem 4 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.842096, -0.07021, 0.600873], "rpy": [0.0, 0.0, -4.403254], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.076055, 0.363107, 0.290873], "rpy": [0.0, 0.0, -4.403254], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.006957, -0.534237, 0.290873], "rpy": [0.0, 0.0, -4.403254], "degrees": true}}
queries:
  - {"name": "table_under_pick_04", "start": [-0.2586166082591568, -0.06832807295535594, -0.10020765952862629, -0.9852216544625213, -0.008603114330501677, 0.9172531613920295, 0.5599071375731879], "goal": [1.4429849368618892, 0.8945094497426657, -1.3042463971789429, -2.2205908599877358, -2.7828891421460495, 2.418471709205869, 2.0247747310845434]}
