# A planar 2R arm (links 1.0 and 0.8 m, zero thickness) among five obstacles, one of them
# given in a camera frame. Units: metres, radians (degrees where "degrees: true").
robot: {name: planar2r, l1: 1.0, l2: 0.8, link_radius: 0.0}
frames:
  camera: {position: [0.0, 2.0, 1.5], rpy: [180, 0, -90], degrees: true}   # base <- camera
obstacles:
  - {type: point, position: [1.45, 0.35], name: pin}
  - {type: segment, points: [[-0.4, 1.2], [0.5, 1.35]], name: rail}
  - {type: polygon, vertices: [[0.9, -0.9], [1.4, -0.7], [1.0, -0.4]], name: triangle}
  - {type: polygon, name: ell,
     vertices: [[-1.5, -0.6], [-0.9, -0.6], [-0.9, -0.45], [-1.3, -0.45], [-1.3, 0.2], [-1.5, 0.2]]}
  - {type: box, size: [0.3, 0.2, 0.5], pose: {position: [0.4, 1.0, 1.5]}, frame: camera,
     name: crate}
queries:  # joint angles in degrees; the straight joint-space segment collides
  - {name: q1, start: [-47.2, 4.1], goal: [58.6, -80.9], degrees: true}
  - {name: q2, start: [-130.3, 103.7], goal: [61.3, 4.5], degrees: true}
  - {name: q3, start: [10.0, -20.0], goal: [120.0, 30.0], degrees: true}
