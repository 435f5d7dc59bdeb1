# Two segments across a 10 m × 10 m map, 0.2 m apart: a narrow gap, and ways round both ends
# (a point robot). Published LOS goes round on `beside_gap` (a gap its rotation steps over is,
# to it, a wall) and through it on `below_gap`, where the walk nears the gap before it turns.
robot: {name: point2d, bounds: [[0.0, 10.0], [0.0, 10.0]]}
obstacles:
  - {type: segment, name: lower_segment, points: [[5.0, 1.5], [5.0, 4.9]]}
  - {type: segment, name: upper_segment, points: [[5.0, 5.1], [5.0, 8.5]]}
queries:
  - {name: beside_gap, start: [1.0, 4.2], goal: [9.0, 6.0]}
  - {name: below_gap, start: [1.0, 3.0], goal: [9.0, 6.5]}
