schema: pnlidar.pipeline/v1
name: learning-online-places
description: >
  The stationary robot's online learning (online_stationary.yaml: 5 + 5 hand labels, rounds of
  100 + 100 samples, 11 trainings, the same 50 held-out scans) with the evidence that measured
  best (docs/learning.md, "Still places"). N-expert: experts.still_places, which needs no tracks.
  A cluster becomes a negative where a place of the floor has been seen for 60 s, every view of
  it within its largest (the union of the views at most 5 cm wider or deeper), one sample a
  second a place (and every scan where the model calls it human); a place outlives the occlusions that end the tracks of still objects in a
  crowd, so most of the hall's furniture gives negatives, not only the few objects where nobody
  passes. A walker drags its place along, so a person who walked in and stopped never qualifies.
  P-expert: every cluster of a human-like trajectory whose height is within 0.2 m of the
  track's median (not parts of people) and whose width is within a factor 1.2 of its median (not
  a person merged with a neighbour), unless the track keeps within 1.5 m of a track 0.4 m taller
  (a trolley and its pusher, a child led by the hand) or its median width is above 0.85 m (a
  group walking as one cluster). The learner keeps every 4th place and track out of
  training, and a retrained model replaces the one in use only if its mean log-likelihood on
  those long-evidence samples and the hand labels is no worse. Nothing reads the truth.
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
    params: {model_lag: 10, grid_search: true, gate_score: log_likelihood}   # a round trains beside the next 10 frames, then is used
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
    params: {require_human: false, max_height_change: 0.2, max_width_ratio: 1.2, escort_distance: 1.5,
             max_median_width: 0.85}
  - name: n_expert
    type: experts.still_places
    inputs: {detections: classify.detections}
    params: {require_human: false, min_still_time: 60, extent_margin: 0.05, min_sample_interval: 1.0,
             every_correction: true}
  - name: learner
    type: learning.batch
    inputs: {initial: seed_labels.samples, positive: p_expert.samples, negative: n_expert.samples}
    params: {initial_positives: 5, initial_negatives: 5, round_positives: 100, round_negatives: 100,
             max_rounds: 11, validation: true, sequence_range: [0, 6999]}   # never a sample of the held-out scans
  - name: learning
    type: eval.learning
    inputs: {detections: classify.detections, truth: source.truth, p_samples: p_expert.samples,
             n_samples: n_expert.samples}
    params: {test_sequence_range: [7200, -1], range: [0.5, 25], recall_counts: corrections}
