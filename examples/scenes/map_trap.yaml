# Three walls standing alternately on the lower and the upper edge of a 10 m × 10 m map: a
# zigzag corridor (a point robot). A path exists, but the map's boundary, which published LOS
# follows, is cut by the walls: it fails here; LOS+RRTConnect, RRTConnect and A* do not.
robot: {name: point2d, bounds: [[0.0, 10.0], [0.0, 10.0]]}
obstacles:
  - {type: polygon, name: first_wall, vertices: [[2.5, 0.0], [3.0, 0.0], [3.0, 8.0], [2.5, 8.0]]}
  - {type: polygon, name: second_wall, vertices: [[5.0, 2.0], [5.5, 2.0], [5.5, 10.0], [5.0, 10.0]]}
  - {type: polygon, name: third_wall, vertices: [[7.5, 0.0], [8.0, 0.0], [8.0, 8.0], [7.5, 8.0]]}
queries:
  - {name: zigzag, start: [1.0, 1.0], goal: [9.0, 1.0]}
  - {name: zigzag_back, start: [9.0, 9.0], goal: [1.0, 9.0]}
