# Table 5 of Yan et al. (2020): the two people of two_people_crossing.yaml (the same paths, the
# same 172 scans), in a hall with furniture, as the L-CAS lab had. The online learner needs
# static things to make mistakes on: with the empty hall of Table 4 no background cluster is of
# human size, so neither a hand-labelled negative nor the N-expert would have anything to take.
# The furniture stands at least 3 m from both paths, so the people segment as in Table 4.
name: two_people_crossing_furnished
frames: 172
layout_seed: 1

sensor:
  model: vlp16
  mount_height: 0.8

robot:
  pose: [0, 0, 0]

room:
  bounds: [-30, -35, 45, 35]
  wall_height: 10

objects:
  - {type: pillar, at: [6, -7], radius: 0.3}
  - {type: pillar, at: [22, 8], radius: 0.3}
  - {type: plant, at: [4, 5]}
  - {type: plant, at: [15, -8]}
  - {type: plant, at: [24, -4], radius: 0.5, height: 1.8}
  - {type: bin, at: [8, 4]}
  - {type: bin, at: [-3, -4]}
  - {type: chair, at: [14, 8.5], yaw: 180}
  - {type: chair, at: [7, -5], yaw: 45}
  - {type: table, at: [-5, 6], radius: 0.45}
  - {type: box, name: sign, at: [27, 6], size: [0.5, 0.5], height: 1.2}
  - {type: bench, at: [17, -10]}

people:
  # Person 1 (id 1): 24 m in 17.1 s.
  - kind: walker
    height: 1.78
    speed: 1.4035
    path: [[25, 0], [1, 0]]
    repeat: none
  # Person 2 (id 2): across at x = 19 m, over to x = 11 m, across again; also 24 m.
  - kind: walker
    height: 1.70
    speed: 1.4035
    path: [[19, -4], [19, 4], [11, 4], [11, -4]]
    repeat: none
