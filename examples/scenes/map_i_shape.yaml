# The thesis's I-shaped obstacle in a 10 m × 10 m map, with short and long queries of positive
# and negative slope (a point robot).
robot: {name: point2d, bounds: [[0.0, 10.0], [0.0, 10.0]]}
obstacles:
  - {type: polygon, name: top_flange, vertices: [[3.0, 7.0], [7.0, 7.0], [7.0, 7.6], [3.0, 7.6]]}
  - {type: polygon, name: web, vertices: [[4.7, 3.0], [5.3, 3.0], [5.3, 7.0], [4.7, 7.0]]}
  - {type: polygon, name: bottom_flange, vertices: [[3.0, 2.4], [7.0, 2.4], [7.0, 3.0], [3.0, 3.0]]}
queries:
  - {name: short_positive, start: [3.5, 4.0], goal: [6.5, 6.0]}
  - {name: short_negative, start: [3.5, 6.0], goal: [6.5, 4.0]}
  - {name: long_positive, start: [1.0, 1.5], goal: [9.0, 8.5]}
  - {name: long_negative, start: [1.0, 8.5], goal: [9.0, 1.5]}
  - {name: across, start: [1.0, 5.0], goal: [9.0, 5.2]}
