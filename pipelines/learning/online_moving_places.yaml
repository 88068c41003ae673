schema: pnlidar.pipeline/v1
extends: online_places.yaml
name: learning-online-moving-places
description: >
  online_places.yaml's experts and gate with the robot driving through the atrium
  (atrium_moving, noisy odometry; the scans and held-out scans of online_moving.yaml). The
  odometry drifts by decimetres over one place's minute, more than the still places allow, so
  a scan matcher (localization.scan_match) first corrects each scan's pose against a map of
  the hall's structure above people's heads; every stage after it places clusters in that
  frame. The still places judge each side of an object by the views from about that side
  (n_expert.view_sector: 15): a sensor driving round a person sees their width from one side
  and their depth from another, which together cover a step. The gate compares the models'
  AP on the long-evidence samples, not their log-likelihood: with the robot driving, the validation negatives hold more mistakes (still
  people), and a confident new model pays for each far more than the uncertain first one, so
  the likelihood gate kept the first model at two of five seeds (docs/learning.md). Nothing
  reads the truth.
set:
  - source.scenario=../scenarios/atrium_moving.yaml
  - "source.segments=[[0, 6000, 1], [6050, 50, 23]]"
  - "seed_labels.sequence_range=[0, 5999]"
  - "learner.sequence_range=[0, 5999]"
  - "learning.test_sequence_range=[6050, -1]"
  - learner.max_rounds=8
  - ground.inputs.cloud=localize.cloud
  - classify.gate_score=ap
  - n_expert.view_sector=15
stages:
  - name: localize
    type: localization.scan_match
    inputs: {cloud: source.cloud}
  # How far the poses are from the truth, before and after the scan matcher (scores only).
  - name: odometry_error
    type: eval.localization
    inputs: {cloud: source.cloud, truth: source.truth}
  - name: pose_error
    type: eval.localization
    inputs: {cloud: localize.cloud, truth: source.truth}
