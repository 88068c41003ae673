# The clustering precision experiment of Yan et al. (2020), Sec. 7.1 and Table 4: in a large
# open space one person walks from 25 m straight towards the sensor and stops 1 m in front of
# it, while another crosses from side to side, first at 19 m and then at 11 m. 172 scans at
# 10 Hz (17.1 s between the first and the last).
name: two_people_crossing
frames: 172
layout_seed: 1

sensor:
  model: vlp16
  mount_height: 0.8

robot:
  pose: [0, 0, 0]

room:                         # only far walls: a large, empty hall
  bounds: [-30, -35, 45, 35]
  wall_height: 10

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
