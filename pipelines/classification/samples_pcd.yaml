schema: pnlidar.pipeline/v1
name: classification-samples-pcd
description: >
  Labelled training samples from a PCD folder with L-CAS labels (label/<frame>.txt), such as
  an L-CAS sequence or what `pnlidar simulate` and `pnlidar convert` write: every cluster of
  human size that overlaps a labelled pedestrian by more than 50 % (3-D IoU) is a positive,
  and as many random background clusters of the same frames are negatives (1:1). The rows go
  to <output>/samples.libsvm with its sidecar, for `pnlidar train`. Point it at the folder
  with PCD_DIR; by default sim/ at the repository root (`pnlidar simulate
  two_people_crossing --output sim/`).
seed: 2020
stages:
  # Frames without a label file carry no truth, and the annotator skips them.
  - name: source
    type: sources.pcd
    params: {path: "${PCD_DIR:-../../sim}"}
  - name: ground
    type: filters.ground_z
    inputs: {cloud: source.cloud}
    params: {z_min: -0.8}
  - name: cluster
    type: clustering.adaptive
    inputs: {cloud: ground.cloud}
  - name: candidates
    type: filters.human_size
    inputs: {clusters: cluster.clusters}
  - name: features
    type: features.cluster
    inputs: {clusters: candidates.clusters}
    params: {set: [f1, f2, f3, f4, f8, f9, f10]}
  # Consecutive scans show the same people in nearly the same pose: a positive is kept with
  # probability keep_probability, which spreads the samples over the sequence.
  - name: annotator
    type: experts.truth
    inputs: {features: features.features, truth: source.truth}
    params: {mode: stream, positives: 1000, negatives: 1000, keep_probability: 0.5}
  - name: samples
    type: sinks.samples
    inputs: {samples: annotator.samples}
