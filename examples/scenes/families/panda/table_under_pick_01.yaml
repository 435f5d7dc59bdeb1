# table_under_pick problem 1 for the panda (armplan.bench.families, seed 0):
# obstacles jittered, start and goal IK solutions of sampled grasp poses; radians.
robot: {"name": "panda"}
obstacles:
  - {"type": "box", "name": "table", "size": [0.5, 1.0, 0.04], "pose": {"position": [0.83123, 0.066258, 0.617016], "rpy": [0.0, 0.0, 5.578401], "degrees": true}}
  - {"type": "box", "name": "leg_left", "size": [0.04, 0.04, 0.58], "pose": {"position": [0.986539, 0.533569, 0.307016], "rpy": [0.0, 0.0, 5.578401], "degrees": true}}
  - {"type": "box", "name": "leg_right", "size": [0.04, 0.04, 0.58], "pose": {"position": [1.074026, -0.362169, 0.307016], "rpy": [0.0, 0.0, 5.578401], "degrees": true}}
queries:
  - {"name": "table_under_pick_01", "start": [2.39828353622347, -0.5893319484226337, -0.8610540548377585, -0.7685666320313066, -0.9253608990612171, 0.5559620801540612, -1.7139095645467428], "goal": [1.9119464218390732, -0.4434686126862982, -1.9848498777467976, -2.3275134694876187, 2.8910002721916364, 2.2635317862523188, 1.9662251258381551]}
