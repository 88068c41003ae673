schema: pnlidar.pipeline/v1
name: learning-online-stationary
description: >
  Online learning (Secs. 3, 5.2, 7.3.1; Fig. 15, left): the classifier starts from 5 positive and
  5 negative labelled samples of the first scans of atrium_stationary, then learns from its own
  tracker through the P-N experts, retrained every 100 new positives and 100 new negatives up to
  11 trainings (1,005 + 1,005 samples). Every round's model is scored on the 50 held-out scans of
  the offline baseline (pipelines/learning/offline_fidgeting.yaml). The standing and sitting
  people fidget (shift, step, turn, gesture), as the N-expert's premise expects of people; with
  --set source.idle_motion=sway they stand stiller than the furniture (docs/learning.md). As the
  authors' online detector, every training chooses C and gamma by cross validation.
seed: 2020
execution: {deterministic: true, workers: 1}
stages:
  - name: source
    type: sources.simulator
    params:
      scenario: ../scenarios/atrium_stationary.yaml
      segments: [[0, 7000, 1], [7200, 50, 96]]   # learn on ~12 minutes at 10 Hz, then the held-out scans
      idle_motion: fidget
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
  - name: classify
    type: classifiers.svm
    inputs: {features: features.features}
    params: {model_lag: 10, grid_search: true}   # a round trains beside the next 10 frames, then is used
  - name: track
    type: trackers.ukf
    inputs: {clusters: candidates.clusters}
  # The hand labels: 5 people and 5 background clusters from the first scans.
  - name: seed_labels
    type: experts.truth
    inputs: {features: features.features, truth: source.truth}
    params: {mode: stream, positives: 5, negatives: 5, sequence_range: [0, 6999]}
  - name: p_expert
    type: experts.p
    inputs: {tracks: track.tracks, detections: classify.detections}
  - name: n_expert
    type: experts.n
    inputs: {tracks: track.tracks, detections: classify.detections}
  - name: learner
    type: learning.batch
    inputs: {initial: seed_labels.samples, positive: p_expert.samples, negative: n_expert.samples}
    params: {initial_positives: 5, initial_negatives: 5, round_positives: 100, round_negatives: 100,
             max_rounds: 11, sequence_range: [0, 6999]}   # never a sample of the held-out scans
  - name: learning
    type: eval.learning
    inputs: {detections: classify.detections, truth: source.truth, p_samples: p_expert.samples,
             n_samples: n_expert.samples}
    params: {test_sequence_range: [7200, -1], range: [0.5, 25], recall_counts: corrections}
