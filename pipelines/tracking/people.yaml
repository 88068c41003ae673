schema: pnlidar.pipeline/v1
name: tracking-people
description: >
  People tracks (issue 12): the paper's detector and UKF tracker on the stationary atrium, with
  the offline SVM of classification/offline_svm.yaml, tracking by detection and keeping
  identities through gaps. The SVM is trained first, on 1,000 labelled
  people and 1,000 background clusters of the first ten minutes (one scan a second); then 600
  scans (one minute at 10 Hz) from minute 12 on, which it never saw, are tracked. trackers.ukf
  follows the human-size clusters the SVM flags human (tracking by detection; its `tracks`,
  scored by `all`) and confirms as people the tracks whose clusters the SVM votes human (its
  `people`, scored by `people`): the summed log-odds of P(human) must reach person_confirm
  after person_min_votes votes, and a person is given up only below person_release. People in
  a crowd vanish for seconds (hidden, merged, a few points at 17 m): a track coasts for up to
  4 s (40 scans, 2 m² of position variance), but takes an observation only within 0.5 m of
  where it should be (plus 0.3 m for each second unseen), so that a coasting track does not
  jump to a neighbour; and a person lost for 5 scans or more passes its
  identity to a new person found within 3 m (plus 0.2 m a second) of where it would be, up to
  30 s later. The 121 s gap after the training scans ends every track they started, and the
  scores count only the test scans.
seed: 42
execution: {deterministic: true}
stages:
  - name: source
    type: sources.simulator
    params:
      scenario: ../scenarios/atrium_stationary.yaml
      segments: [[0, 600, 10], [7200, 600, 1]]   # [first, count, stride]: training, then tracked scans
  - name: ground
    type: filters.ground_z
    inputs: {cloud: source.cloud}
    params: {z_min: -0.8}
  - name: cluster
    type: clustering.adaptive
    inputs: {cloud: ground.cloud}
    params: {min_points: 5, max_points: 30000}
  - name: refine
    type: clustering.refine
    inputs: {clusters: cluster.clusters}
  - name: humans
    type: filters.human_size
    inputs: {clusters: refine.clusters}
  - name: features
    type: features.cluster
    inputs: {clusters: humans.clusters}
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
    params: {threshold: 0.5, model_lag: 0}       # the tracked scans start right after training
  - name: track
    type: trackers.ukf
    inputs: {clusters: humans.clusters, detections: classify.detections}
    params:
      observe: human
      max_misses: 40
      max_position_variance: 2.0
      reach: 0.5                 # m from the predicted position ...
      reach_growth: 0.3          # ... plus this per second unseen
      person_relink_seconds: 30
      person_relink_distance: 3.0
      person_relink_spread: 0.2
      person_relink_misses: 5
  - name: all
    type: eval.tracking
    inputs: {tracks: track.tracks, truth: source.truth}
    params: {sequence_range: [7200, -1]}
  - name: people
    type: eval.tracking
    inputs: {tracks: track.people, truth: source.truth}
    params: {sequence_range: [7200, -1]}
