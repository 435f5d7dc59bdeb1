# The Panda among obstacles like pyroboplan's example scene: a ground box under the base
# (its top 1 mm below panda_link0), two spheres and two boxes. Positions in metres, base frame.
robot: {name: panda}
obstacles:
  - {type: box, name: ground, size: [2.0, 2.0, 0.3], pose: {position: [0.0, 0.0, -0.151]}}
  - {type: sphere, name: sphere_1, radius: 0.2, pose: {position: [0.0, 0.1, 1.1]}}
  - {type: sphere, name: sphere_2, radius: 0.25, pose: {position: [0.5, 0.5, 0.5]}}
  - {type: box, name: box_1, size: [0.25, 0.55, 0.55], pose: {position: [-0.5, 0.5, 0.7]}}
  - {type: box, name: box_2, size: [0.33, 0.33, 0.33], pose: {position: [-0.5, -0.5, 0.75]}}
