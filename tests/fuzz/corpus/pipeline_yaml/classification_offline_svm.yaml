schema: pnlidar.pipeline/v1
name: classification-offline-svm
description: >
  The paper's offline baseline (Sec. 7.3.1): an SVM trained on 1,000 labelled people and 1,000
  random background clusters from the first ten minutes of atrium_stationary (one scan a second),
  then tested on 50 scans spread over its last eight minutes, with standing and sitting people
  from 0.5 m to 25 m. Features: the paper's set (f1-f4, f8-f10, 71 dimensions).
seed: 2020
execution: {deterministic: true}
stages:
  - name: source
    type: sources.simulator
    params:
      scenario: ../scenarios/atrium_stationary.yaml
      segments: [[0, 600, 10], [7200, 50, 96]]   # [first, count, stride]: training, then test scans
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
    params: {mode: uniform, positives: 1000, negatives: 1000, sequence_range: [0, 5990]}
  - name: learner
    type: learning.batch
    inputs: {initial: annotator.samples}
    params: {initial_positives: 1000, initial_negatives: 1000, max_rounds: 1}
  - name: classify
    type: classifiers.svm
    inputs: {features: features.features}
    params: {threshold: 0.5, model_lag: 0}       # the test scans start right after training
  # The paper's protocol: the labelled people that have a cluster (its test set held "567 single
  # persons with respective clusters").
  - name: classification
    type: eval.classification
    inputs: {detections: classify.detections, truth: source.truth}
    params: {sequence_range: [7200, -1], range: [0.5, 25], unclustered: ignored}
  # End to end: every visible person counts, and those the segmentation lost are misses.
  - name: detection
    type: eval.classification
    inputs: {detections: classify.detections, truth: source.truth}
    params: {sequence_range: [7200, -1], range: [0.5, 25], unclustered: missed}
