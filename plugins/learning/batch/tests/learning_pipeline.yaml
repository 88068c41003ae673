schema: pnlidar.pipeline/v1
name: resume-learning-test
description: >
  A short online-learning run for the resume tests (tests/resume_pipeline_test.cpp and
  tests/cli/resume_test.sh): simulated atrium scans, an annotator taking one visible person in
  ten (60 of each class at most), rounds every 10 new samples of each class, an SVM.
seed: 3
stages:
  - name: source
    type: sources.simulator
    params: {scenario: ../../../../pipelines/scenarios/atrium_stationary.yaml, frames: 200}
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
  - name: annotator
    type: experts.truth
    inputs: {features: features.features, truth: source.truth}
    params: {mode: stream, positives: 60, negatives: 60, keep_probability: 0.1}
  - name: learner
    type: learning.batch
    inputs: {initial: annotator.samples}
    params: {initial_positives: 5, initial_negatives: 5, round_positives: 10, round_negatives: 10}
  - name: classify
    type: classifiers.svm
    inputs: {features: features.features}
