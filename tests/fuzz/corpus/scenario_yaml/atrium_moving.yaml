# A crowded university atrium, after the L-CAS dataset's Minerva building (Yan et al. 2020,
# Sec. 6): a stationary robot with its VLP-16 0.8 m above the floor, 20 minutes at 10 Hz.
# Walkers, groups, children, trolleys, people standing and sitting, from 0.5 m to past 30 m.
# Everyone loops or comes back, so the hall never empties.
layout_seed: 2016

sensor:
  model: vlp16
  mount_height: 0.8

room:
  bounds: [-14, -16, 36, 16]    # 50 m x 32 m
  wall_height: 14
  ceiling_height: 14
  floor_material: floor_tiles
  wall_material: painted

materials:
  dark_wood: {reflectivity: 0.18}
  shopfront: {reflectivity: 0.06, transmission: 0.75, grazing_dropout_deg: 60}

objects:
  # Two rows of pillars, and two in the middle of the hall.
  - {type: pillar, at: [-6, -9], radius: 0.35}
  - {type: pillar, at: [6, -9], radius: 0.35}
  - {type: pillar, at: [18, -9], radius: 0.35}
  - {type: pillar, at: [30, -9], radius: 0.35}
  - {type: pillar, at: [-6, 9], radius: 0.35}
  - {type: pillar, at: [6, 9], radius: 0.35}
  - {type: pillar, at: [18, 9], radius: 0.35}
  - {type: pillar, at: [30, 9], radius: 0.35}
  - {type: pillar, at: [12, -3], size: [0.6, 0.6]}
  - {type: pillar, at: [24, 3], size: [0.6, 0.6]}

  # Shop fronts along the north side and the glass entrance at the east end.
  - {type: glass, name: shopfront west, from: [-12, 13], to: [4, 13], height: 3.5, material: shopfront}
  - {type: glass, name: shopfront east, from: [8, 13], to: [26, 13], height: 3.5, material: shopfront}
  - {type: wall, name: shop divider, from: [4, 13], to: [8, 13], height: 3.5, thickness: 0.3}
  - {type: glass, name: entrance, from: [34, -6], to: [34, 6], height: 4}

  # Cafe in the south-west corner.
  - {type: table, at: [-8, -5], radius: 0.45}
  - {type: table, at: [-10.5, -8], radius: 0.45}
  - {type: table, at: [-5.5, -6.5], radius: 0.45}
  - {type: table, at: [-9, -12], size: [1.4, 0.8], material: dark_wood}
  - {type: chair, at: [-10.5, -8.8], yaw: 90}
  - {type: chair, at: [-5.5, -5.7], yaw: -90}
  - {type: chair, at: [-9.9, -12], yaw: 0}
  - {type: box, name: cafe counter, at: [-12.5, -3], size: [1.0, 4.0], height: 1.1, material: dark_wood}

  # Benches along the south wall, a reception desk, an information stand.
  - {type: bench, at: [8, -14.5]}
  - {type: bench, at: [14, -14.5]}
  - {type: box, name: reception desk, at: [22, -12.5], size: [4, 1.2], height: 1.1}
  - {type: box, name: information stand, at: [9, 3], size: [0.6, 0.6], height: 1.6, material: painted}

  # Clutter.
  - {type: plant, at: [2, 11.5]}
  - {type: plant, at: [14, 11.5]}
  - {type: plant, at: [28, 11.5], radius: 0.5, height: 1.8}
  - {type: plant, at: [-12.5, 6]}
  - {type: bin, at: [4.5, -12]}
  - {type: bin, at: [20, 11.8]}
  - {type: bin, at: [-1.5, 9.5]}
  - {type: trolley, at: [11, -14.6], yaw: 180}

people:
  # At the cafe tables and on a bench.
  - {kind: sitting, at: [-8.75, -5], heading: 0, height: 1.72}
  - {kind: sitting, at: [-7.25, -5], heading: 180, height: 1.62}
  - {kind: sitting, at: [-10.5, -7.25], heading: -90, height: 1.80}
  - {kind: sitting, at: [-6.25, -6.5], heading: 0, height: 1.58}
  - {kind: sitting, at: [7.5, -14.45], heading: 90, height: 1.75, chair: false, seat_height: 0.45}
  - {kind: sitting, at: [8.6, -14.45], heading: 90, height: 1.20, chair: false, seat_height: 0.45}

  # Standing: at the reception desk, two chatting, one waiting near the entrance.
  - {kind: standing, at: [22, -11.2], heading: -90, height: 1.68}
  - {kind: standing, at: [3, 5], heading: 20, height: 1.83}
  - {kind: standing, at: [3.8, 5.3], heading: -160, height: 1.64}
  - {kind: standing, at: [30, -2.5], heading: 180, height: 1.77}
  # Someone curious about the robot, for a minute, half a metre away.
  - {kind: standing, at: [-0.7, -0.5], heading: 35, height: 1.70, start_time: 60, end_time: 120}

  # Walkers passing close to the sensor.
  - {kind: walker, height: 1.76, speed: 1.3, path: [[-12, 0.9], [33, 0.9]], repeat: pingpong}
  - {kind: walker, height: 1.60, speed: 1.0, path: [[1.6, -14], [1.6, 10.5]], repeat: pingpong}

  # Groups walking side by side (the last one an adult with a child).
  - {kind: group, heights: [1.75, 1.62], speed: 1.1, path: [[-10, 2], [22, 7], [32, -4], [10, -7]], repeat: loop}
  - {kind: group, heights: [1.80, 1.70, 1.66], spacing: 0.65, speed: 0.9, path: [[33, 6.5], [-4, 7], [-11, -1]], repeat: pingpong}
  - {kind: group, heights: [1.78, 1.12], spacing: 0.6, speed: 0.8, path: [[26, -6], [2, -4], [-4, -3], [-3, 3], [26, 7.5]], repeat: loop, start_offset: 20}

  # A porter with a trolley along the south side.
  - {kind: trolley_pusher, height: 1.82, speed: 1.0, path: [[-4, -10.2], [32, -10.2]], repeat: pingpong}

crowds:
  - count: 17
    area: [-12, -14, 34, 12]
    mix: {walker: 0.8, child: 0.1, trolley_pusher: 0.1}
    height: [1.55, 1.95]
    speed: [0.7, 1.5]
    waypoints: 5
    repeat: loop
  - count: 3
    area: [-12, -14, 34, 12]
    mix: {standing: 1}

# The atrium of atrium_stationary.yaml, with the robot driving a 52 m loop through it at
# 0.6 m/s (the L-CAS robot was limited to 2.52 km/h = 0.7 m/s), 12 minutes at 10 Hz. Points
# stay in the sensor frame; each frame carries the true pose and the noisy odometry pose.
name: atrium_moving
frames: 7200

robot:
  path: [[0, 0], [20, 0], [20, -6], [0, -6]]
  speed: 0.6
  repeat: loop
  odometry_noise:
    translation_per_m: 0.02    # m of error per sqrt(m) driven
    rotation_per_rad: 0.02     # rad per sqrt(rad) turned
    rotation_per_m: 0.005      # rad per sqrt(m) driven
