# The IRB 120 among three 0.2 m boxes (the collision-rate scene of `armplan bench collision`).
robot: {name: irb120}
obstacles:
  - {type: box, name: front, size: [0.2, 0.2, 0.2], pose: {position: [0.45, 0.0, 0.3]}}
  - {type: box, name: left, size: [0.2, 0.2, 0.2], pose: {position: [0.0, 0.4, 0.5]}}
  - {type: box, name: back, size: [0.2, 0.2, 0.2], pose: {position: [-0.3, -0.3, 0.2]}}
