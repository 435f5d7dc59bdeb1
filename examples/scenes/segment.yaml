# One segment crossing the circle of radius l1 (touches both links).
robot: {name: planar2r, l1: 1.0, l2: 0.8, link_radius: 0.0}
obstacles:
  - {type: segment, points: [[0.6, 0.9], [1.3, 0.2]], name: rail}
