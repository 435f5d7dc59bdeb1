# One segment crossing the circle of radius l1 (touches both links).
robot: {name: planar2r, l1: 1.0, l2: 0.8, link_radius: 0.0}
obstacles:
  - {type: segment, points: [[0.6, 0.9], [1.3, 0.2]], name: rail}
queries:  # joint angles in degrees; the straight joint-space segment collides
  - {name: q1, start: [62.4, -107.2], goal: [144.5, -101.8], degrees: true}
  - {name: q2, start: [-91.8, 124.3], goal: [87.1, 16.5], degrees: true}
