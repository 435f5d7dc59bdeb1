# A point robot in a 10 m × 6 m map: two walls leave a passage between them.
robot: {name: point2d, bounds: [[0.0, 10.0], [0.0, 6.0]]}
obstacles:
  - {type: polygon, name: lower_wall, vertices: [[4.0, 0.0], [5.0, 0.0], [5.0, 4.0], [4.0, 4.0]]}
  - {type: polygon, name: upper_wall, vertices: [[6.5, 2.0], [7.5, 2.0], [7.5, 6.0], [6.5, 6.0]]}
queries:
  - {name: across, start: [1.0, 1.0], goal: [9.0, 5.0]}
  - {name: back, start: [9.0, 1.0], goal: [1.0, 5.0]}
