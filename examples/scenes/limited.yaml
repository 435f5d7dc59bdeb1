# A planar 2R arm with joint limits (±150°, ±160°): its C-space is the box of the limits, without
# wrap-around, and the obstacle behind the base is reached by link 2 only from inside them.
robot: {name: planar2r, l1: 1.0, l2: 0.8, link_radius: 0.0, limits: [[-150, 150], [-160, 160]], degrees: true}
obstacles:
  - {type: polygon, name: crate, vertices: [[-1.3, -0.2], [-0.9, -0.2], [-0.9, 0.3], [-1.3, 0.3]]}
  - {type: segment, name: rail, points: [[0.6, 0.9], [1.3, 0.2]]}
  - {type: point, name: pin, position: [0.2, -1.2]}
queries:  # joint angles in degrees; the straight joint-space segment collides
  - {name: q1, start: [-105.6, 137.0], goal: [134.5, 39.0], degrees: true}
  - {name: q2, start: [110.2, -118.8], goal: [-9.9, -71.3], degrees: true}
