# One point obstacle within reach of link 2 only (d > l1).
robot: {name: planar2r, l1: 1.0, l2: 0.8, link_radius: 0.0}
obstacles:
  - {type: point, position: [1.3, 0.5], name: pin}
queries:  # joint angles in degrees
  - {name: q1, start: [10.0, 20.0], goal: [170.0, -60.0], degrees: true}
  - {name: q2, start: [-150.0, 30.0], goal: [40.0, 90.0], degrees: true}
