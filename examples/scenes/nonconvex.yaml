# A U-shaped (non-convex) obstacle: triangulated for coal, a union of edges for the C-space.
robot: {name: planar2r, l1: 1.0, l2: 0.8, link_radius: 0.0}
obstacles:
  - {type: polygon, name: cup,
     vertices: [[0.8, -0.9], [1.5, -0.9], [1.5, -0.2], [1.35, -0.2], [1.35, -0.75], [0.95, -0.75],
                [0.95, -0.2], [0.8, -0.2]]}
