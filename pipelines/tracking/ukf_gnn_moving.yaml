schema: pnlidar.pipeline/v1
extends: ukf_gnn.yaml
name: tracking-ukf-gnn-moving
description: >
  The tracker of ukf_gnn.yaml on the atrium seen from the robot driving its 52 m loop at
  0.6 m/s: each scan carries the odometry pose, which places the cluster centroids in the
  world and is the origin of the polar observation model; CLEAR MOT is scored in the
  odometry frame. 600 scans at 10 Hz.
set:
  - source.scenario=../scenarios/atrium_moving.yaml
