robot: {name: planar2r, l1: 1.0, l2: 0.8, link_radius: 0.0}
obstacles:
  - {type: polygon, vertices: [[1.1, -0.3], [1.5, 0.1], [1.0, 0.3]], name: triangle}
queries:  # joint angles in degrees; the straight joint-space segment collides
  - {name: q1, start: [132.2, -133.6], goal: [-11.9, -80.2], degrees: true}
  - {name: q2, start: [-74.5, 81.8], goal: [-2.5, 127.1], degrees: true}
