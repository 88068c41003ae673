schema: pnlidar.pipeline/v1
extends: online_stationary.yaml
name: learning-online-moving
description: >
  Fig. 15, right: the same online learning with the robot driving through the atrium
  (atrium_moving, noisy odometry), 8 trainings, scored on 50 held-out scans from the last two
  minutes of the moving sequence.
set:
  - source.scenario=../scenarios/atrium_moving.yaml
  - "source.segments=[[0, 6000, 1], [6050, 50, 23]]"
  - "seed_labels.sequence_range=[0, 5999]"
  - "learner.sequence_range=[0, 5999]"
  - "learning.test_sequence_range=[6050, -1]"
  - learner.max_rounds=8
