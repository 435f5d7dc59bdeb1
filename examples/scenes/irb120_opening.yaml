# The IRB 120 reaching through a 0.22 m square window in a 2 cm wall at x = 0.38 m.
robot: {name: irb120}
obstacles:
  - {type: box, name: wall_left, size: [0.02, 0.4, 1.0], pose: {position: [0.38, 0.31, 0.5]}}
  - {type: box, name: wall_right, size: [0.02, 0.4, 1.0], pose: {position: [0.38, -0.31, 0.5]}}
  - {type: box, name: wall_below, size: [0.02, 0.22, 0.39], pose: {position: [0.38, 0.0, 0.195]}}
  - {type: box, name: wall_above, size: [0.02, 0.22, 0.39], pose: {position: [0.38, 0.0, 0.805]}}
queries:  # joint angles in degrees
  - {name: side_to_through, degrees: true,
     start: [126.74, 31.15, -7.45, -39.59, -21.37, -208.41],
     goal: [-3.41, 39.74, -21.52, 72.31, -76.3, -142.15]}
  - {name: back_to_through, degrees: true,
     start: [-153.23, 3.28, -26.08, 133.49, 31.01, 11.29],
     goal: [-3.41, 39.74, -21.52, 72.31, -76.3, -142.15]}
  - {name: through_to_side, degrees: true,
     start: [-3.41, 39.74, -21.52, 72.31, -76.3, -142.15],
     goal: [126.74, 31.15, -7.45, -39.59, -21.37, -208.41]}
