# The IRB 120 reaching past a crate: the goal pose (the tool at 0.56 m in front, right) has 18
# IK solutions; the crate blocks the nearest to the start and 13 more, and 4 reach round it
# (the pose-to-trajectory demo: `armplan plan-pose --scene examples/scenes/irb120_pick.yaml
# --query pick`). The query's goal is one IK solution: plan-pose plans to its pose.
robot: {name: irb120}
obstacles:
  - {type: box, name: crate, size: [0.188, 0.078, 0.072], pose: {position: [0.112, -0.164, 0.404]}}
queries:  # joint angles in degrees
  - {name: pick, degrees: true, start: [0.0, -20.0, 30.0, 0.0, 60.0, 0.0],
     goal: [152.19, -86.61, -67.44, -42.37, -27.68, 82.95]}
