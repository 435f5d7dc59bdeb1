# The IRB 120 in front of a two-board shelf (boards at 0.25 and 0.50 m, side walls).
robot: {name: irb120}
obstacles:
  - {type: box, name: lower_board, size: [0.3, 0.6, 0.02], pose: {position: [0.5, 0.0, 0.25]}}
  - {type: box, name: upper_board, size: [0.3, 0.6, 0.02], pose: {position: [0.5, 0.0, 0.50]}}
  - {type: box, name: top_board, size: [0.3, 0.6, 0.02], pose: {position: [0.5, 0.0, 0.75]}}
  - {type: box, name: left_side, size: [0.3, 0.02, 0.76], pose: {position: [0.5, 0.31, 0.38]}}
  - {type: box, name: right_side, size: [0.3, 0.02, 0.76], pose: {position: [0.5, -0.31, 0.38]}}
queries:  # joint angles in degrees
  - {name: lower_to_upper, degrees: true,
     start: [7.57, 27.69, 19.12, -138.09, 14.32, -326.47],
     goal: [25.15, 25.78, -29.54, -87.95, 54.21, -28.7]}
  - {name: back_to_lower, degrees: true,
     start: [-153.23, 3.28, -26.08, 133.49, 31.01, 11.29],
     goal: [7.57, 27.69, 19.12, -138.09, 14.32, -326.47]}
  - {name: back_to_upper, degrees: true,
     start: [-153.23, 3.28, -26.08, 133.49, 31.01, 11.29],
     goal: [25.15, 25.78, -29.54, -87.95, 54.21, -28.7]}
