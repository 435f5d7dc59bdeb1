robot: {name: planar2r, l1: 1.0, l2: 0.8, link_radius: 0.0}
obstacles:
  - {type: polygon, vertices: [[-0.3, 0.7], [0.3, 0.7], [0.3, 1.0], [-0.3, 1.0]], name: slab}
queries:  # joint angles in degrees; the straight joint-space segment collides
  - {name: q1, start: [58.6, -80.9], goal: [-130.3, 103.7], degrees: true}
  - {name: q2, start: [61.3, 4.5], goal: [114.0, 17.7], degrees: true}
