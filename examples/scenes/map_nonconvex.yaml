# A complex non-convex obstacle, an E open towards the start, in a 10 m × 10 m map (a point
# robot): the start sits in one of its bays.
robot: {name: point2d, bounds: [[0.0, 10.0], [0.0, 10.0]]}
obstacles:
  - type: polygon
    name: e_shape
    vertices: [[3.0, 2.0], [7.0, 2.0], [7.0, 8.0], [3.0, 8.0], [3.0, 7.0], [6.0, 7.0], [6.0, 5.5],
               [3.0, 5.5], [3.0, 4.5], [6.0, 4.5], [6.0, 3.0], [3.0, 3.0]]
queries:
  - {name: out_of_the_bay, start: [4.0, 6.2], goal: [9.0, 5.0]}
  - {name: round_it, start: [1.0, 5.0], goal: [9.0, 5.0]}
  - {name: into_the_bay, start: [9.0, 1.0], goal: [4.0, 3.8]}
