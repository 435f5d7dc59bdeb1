robot: {name: planar2r, l1: 1.0, l2: 0.8, link_radius: 0.0}
obstacles:
  - {type: polygon, vertices: [[-0.3, 0.7], [0.3, 0.7], [0.3, 1.0], [-0.3, 1.0]], name: slab}
