# A planar 2R arm with joint limits (±150°, ±160°): its C-space is the box of the limits, without
# wrap-around, and the obstacle behind the base is reached by link 2 only from inside them.
robot: {name: planar2r, l1: 1.0, l2: 0.8, link_radius: 0.0, limits: [[-150, 150], [-160, 160]], degrees: true}
obstacles:
  - {type: polygon, name: crate, vertices: [[-1.3, -0.2], [-0.9, -0.2], [-0.9, 0.3], [-1.3, 0.3]]}
  - {type: segment, name: rail, points: [[0.6, 0.9], [1.3, 0.2]]}
  - {type: point, name: pin, position: [0.2, -1.2]}
