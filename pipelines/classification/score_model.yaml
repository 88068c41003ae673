schema: pnlidar.pipeline/v1
name: classification-score-model
description: >
  Scores a saved classifier on the 50 held-out scans of the offline baseline and of every
  online-learning round (atrium_stationary, fidgeting idle people, people from 0.5 m to 25 m),
  with the paper's protocol (people a cluster overlaps). Give the model:
  --set classify.model=runs/x/models/classify/latest.json. For the still people of
  offline_svm.yaml's scans: --set source.idle_motion=sway.
seed: 2020
execution: {deterministic: true}
stages:
  - name: source
    type: sources.simulator
    params:
      scenario: ../scenarios/atrium_stationary.yaml
      segments: [[7200, 50, 96]]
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
  - name: classification
    type: eval.classification
    inputs: {detections: classify.detections, truth: source.truth}
    params: {sequence_range: [7200, -1], range: [0.5, 25], unclustered: ignored, require_model: true}
