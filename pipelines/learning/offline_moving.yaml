schema: pnlidar.pipeline/v1
extends: offline_fidgeting.yaml
name: learning-offline-moving
description: >
  Fig. 15's offline baseline for online_moving.yaml: the offline SVM (1,000 labelled people and
  1,000 background clusters, one scan a second of the first 10 minutes) with the robot driving
  through the atrium, scored on the same 50 held-out scans as every online round.
set:
  - source.scenario=../scenarios/atrium_moving.yaml
  - "source.segments=[[0, 600, 10], [6050, 50, 23]]"
  - "annotator.sequence_range=[0, 5990]"
  - "classification.sequence_range=[6050, -1]"
  - "detection.sequence_range=[6050, -1]"
