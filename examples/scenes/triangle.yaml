robot: {name: planar2r, l1: 1.0, l2: 0.8, link_radius: 0.0}
obstacles:
  - {type: polygon, vertices: [[1.1, -0.3], [1.5, 0.1], [1.0, 0.3]], name: triangle}
