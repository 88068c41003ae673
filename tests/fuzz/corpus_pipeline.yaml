schema: pnlidar.pipeline/v1
name: fuzz-corpus-samples
description: >
  Seeds for the sample-file fuzz targets (tests/fuzz/make_corpus.sh): the tiny scenario, 20
  positives and 20 negatives from the ground truth, written by sinks.samples and gathered by
  learning.batch (which also writes the origins file).
seed: 2020
execution: {deterministic: true, workers: 1}
stages:
  - name: source
    type: sources.simulator
    params: {scenario: "${SCENARIO:-../../pipelines/scenarios/tiny.yaml}"}
  - name: ground
    type: filters.ground_z
    inputs: {cloud: source.cloud}
    params: {z_min: -0.7}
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
  - name: annotator
    type: experts.truth
    inputs: {features: features.features, truth: source.truth}
    params: {mode: stream, positives: 20, negatives: 20}
  - name: samples
    type: sinks.samples
    inputs: {samples: annotator.samples}
    params: {file: samples.libsvm}
  - name: learner
    type: learning.batch
    inputs: {initial: annotator.samples}
    params: {initial_positives: 5, initial_negatives: 5, round_positives: 5, round_negatives: 5, max_rounds: 3,
             await_model: false}
