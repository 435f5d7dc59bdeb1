# The IRB 120 beside a table (its top 0.30 m high, in front of the robot) with a box on it.
robot: {name: irb120}
obstacles:
  - {type: box, name: table, size: [0.5, 1.0, 0.3], pose: {position: [0.55, 0.0, 0.15]}}
  - {type: box, name: crate, size: [0.12, 0.2, 0.15], pose: {position: [0.45, 0.0, 0.375]}}
queries:  # joint angles in degrees
  - {name: left_to_right, degrees: true,
     start: [-127.26, -40.66, -104.16, 105.9, 99.62, 391.85],
     goal: [-38.25, 39.01, -47.83, 34.41, -9.71, 50.24]}
  - {name: left_to_above, degrees: true,
     start: [-127.26, -40.66, -104.16, 105.9, 99.62, 391.85],
     goal: [-10.73, 44.43, -41.12, 111.59, -44.13, -234.96]}
  - {name: above_to_right, degrees: true,
     start: [-10.73, 44.43, -41.12, 111.59, -44.13, -234.96],
     goal: [-38.25, 39.01, -47.83, 34.41, -9.71, 50.24]}
