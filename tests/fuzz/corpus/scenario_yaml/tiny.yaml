# A small room with three people: quick to load and render, for unit tests.
name: tiny
frames: 20
layout_seed: 7

sensor:
  model: vlp16
  mount_height: 0.8

robot:
  pose: [0, 0, 0]            # x [m], y [m], yaw [deg]

room:
  bounds: [-4, -4, 8, 4]     # xmin, ymin, xmax, ymax [m]
  wall_height: 3
  ceiling_height: 3

objects:
  - {type: pillar, at: [3, 2], radius: 0.3}
  - {type: table, at: [-2, -2.5], radius: 0.4}
  - {type: glass, from: [6, -4], to: [6, -1], height: 2.5}

people:
  - {kind: walker, height: 1.8, speed: 1.2, path: [[5, -2], [5, 2], [2, 2.8]], repeat: pingpong}
  - {kind: standing, at: [4, 0], heading: 180, height: 1.7}
  - {kind: child, height: 1.1, speed: 0.8, path: [[-2, 2], [2, -1]], repeat: pingpong}
