# A point robot and a wall across the map with a 0.3 m gap: the narrow-passage map.
robot: {name: point2d, bounds: [[0.0, 10.0], [0.0, 6.0]]}
obstacles:
  - {type: polygon, name: wall_low, vertices: [[4.8, 0.0], [5.2, 0.0], [5.2, 2.85], [4.8, 2.85]]}
  - {type: polygon, name: wall_high, vertices: [[4.8, 3.15], [5.2, 3.15], [5.2, 6.0], [4.8, 6.0]]}
queries:
  - {name: through, start: [1.0, 3.0], goal: [9.0, 3.0]}
  - {name: corner_to_corner, start: [0.5, 0.5], goal: [9.5, 5.5]}
