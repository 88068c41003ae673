schema: pnlidar.pipeline/v1
extends: offline_svm.yaml
name: classification-end-to-end
description: >
  offline_svm.yaml scored end to end (its `detection` evaluator: every visible person from
  0.5 m to 25 m counts, and those the segmentation lost are misses), with the human-size
  filter's lower bounds on the box's x and y extents lowered from eq. 3's 0.2 m to 0.05 m.
  Eq. 3 measures the box along the sensor's x and y axes, and a person seen straight ahead or
  abeam beyond about 10 m shows the sensor only the front of the body: 0.1-0.2 m along the
  line of sight, so eq. 3 rejects them before the classifier sees them (in this test set,
  251 of the 363 people at 10-20 m that no candidate matched). The upper bounds stay.
set:
  - "candidates.width=[0.05, 1.0]"
  - "candidates.depth=[0.05, 1.0]"
