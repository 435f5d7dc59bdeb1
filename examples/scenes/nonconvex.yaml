# A U-shaped (non-convex) obstacle: triangulated for coal, a union of edges for the C-space.
robot: {name: planar2r, l1: 1.0, l2: 0.8, link_radius: 0.0}
obstacles:
  - {type: polygon, name: cup,
     vertices: [[0.8, -0.9], [1.5, -0.9], [1.5, -0.2], [1.35, -0.2], [1.35, -0.75], [0.95, -0.75],
                [0.95, -0.2], [0.8, -0.2]]}
queries:  # joint angles in degrees; the straight joint-space segment collides
  - {name: q1, start: [-133.7, -0.3], goal: [36.5, -169.7], degrees: true}
  - {name: q2, start: [19.3, -5.9], goal: [-95.3, 108.8], degrees: true}
