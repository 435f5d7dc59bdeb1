# One point obstacle within reach of link 2 only (d > l1).
robot: {name: planar2r, l1: 1.0, l2: 0.8, link_radius: 0.0}
obstacles:
  - {type: point, position: [1.3, 0.5], name: pin}
