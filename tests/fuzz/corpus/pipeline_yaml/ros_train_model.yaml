schema: pnlidar.pipeline/v1
name: ros-train-model
description: >
  A human classifier for pipelines/ros/live.yaml, trained offline on the simulator: 300 labelled
  people and 300 background clusters from five minutes of atrium_stationary (a scan every two
  seconds), with the live pipeline's segmentation and features. `pnlidar run
  pipelines/ros/train_model.yaml -o <dir>` writes <dir>/models/classify/latest.json, which
  live.yaml loads (classify.model). A model trained on your own robot's labelled scans is better.
seed: 2020
execution: {deterministic: true}
stages:
  - name: source
    type: sources.simulator
    params:
      scenario: ../scenarios/atrium_stationary.yaml
      segments: [[0, 130, 20]]   # [first, count, stride]: scans 0 to 2580
  - name: ground
    type: filters.ground_z
    inputs: {cloud: source.cloud}
    params: {z_min: -0.8}
  - name: cluster
    type: clustering.adaptive
    inputs: {cloud: ground.cloud}
  - name: refine
    type: clustering.refine
    inputs: {clusters: cluster.clusters}
  - name: candidates
    type: filters.human_size
    inputs: {clusters: refine.clusters}
  - name: features
    type: features.cluster
    inputs: {clusters: candidates.clusters}
    params: {set: [f1, f2, f3, f4, f8, f9, f10]}
  - name: annotator
    type: experts.truth
    inputs: {features: features.features, truth: source.truth}
    params: {mode: uniform, positives: 300, negatives: 300, sequence_range: [0, 2400]}  # then trained on
  - name: learner
    type: learning.batch
    inputs: {initial: annotator.samples}
    params: {initial_positives: 300, initial_negatives: 300, max_rounds: 1}
  - name: classify
    type: classifiers.svm
    inputs: {features: features.features}
    params: {model_lag: 0}
