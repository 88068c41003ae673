schema: pnlidar.pipeline/v1
name: learning-table5-every5
description: >
  Table 5 of the paper: the stability of online learning on the 172 scans of two people crossing
  (in the furnished hall: pipelines/scenarios/two_people_crossing_furnished.yaml). The classifier
  starts from one labelled person and one background cluster, then is retrained every 5 new
  positives and 5 new negatives from the P-N experts, for 10 retrainings. eval.learning reports
  each round's P+, R+, P-, R- (eq. 15) and the eigenvalues of eq. 14.
  table5_every10.yaml and table5_every20.yaml change only the round size.
seed: 2020
execution: {deterministic: true, workers: 1}
stages:
  - name: source
    type: sources.simulator
    params: {scenario: ../scenarios/two_people_crossing_furnished.yaml}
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
  - name: classify
    type: classifiers.svm
    inputs: {features: features.features}
    params: {model_lag: 1}
  - name: track
    type: trackers.ukf
    inputs: {clusters: candidates.clusters}
  - name: seed_labels
    type: experts.truth
    inputs: {features: features.features, truth: source.truth}
    params: {mode: stream, positives: 1, negatives: 1}
  - name: p_expert
    type: experts.p
    inputs: {tracks: track.tracks, detections: classify.detections}
  # The classifier's false positives here are furniture 20-27 m away, where the tracker's
  # position variance (bearing noise 0.01 rad) is above the authors' 0.02 m2: with it, eq. 13
  # never accepts them and no round is ever trained. The paper tuned these bounds per experiment.
  - name: n_expert
    type: experts.n
    inputs: {tracks: track.tracks, detections: classify.detections}
    params: {max_variance: 0.1}
  - name: learner
    type: learning.batch
    inputs: {initial: seed_labels.samples, positive: p_expert.samples, negative: n_expert.samples}
    params: {initial_positives: 1, initial_negatives: 1, round_positives: 5, round_negatives: 5, max_rounds: 11}
  - name: learning
    type: eval.learning
    inputs: {detections: classify.detections, truth: source.truth, p_samples: p_expert.samples,
             n_samples: n_expert.samples}
    params: {recall_counts: corrections}
