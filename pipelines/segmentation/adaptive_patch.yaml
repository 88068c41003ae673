schema: pnlidar.pipeline/v1
name: segmentation-adaptive-patch
description: >
  The adaptive segmentation of Table 4 (clusters of 5 to 30,000 points, adaptive tolerance
  from nested rings), with the z threshold replaced by local-plane ground removal
  (filters.ground_patch: PCA planes on a concentric zone model, sensor height estimated every
  scan), on the two-people-crossing scene. See docs/ground_removal.md.
seed: 42
stages:
  - name: source
    type: sources.simulator
    params: {scenario: ../scenarios/two_people_crossing.yaml}
  - name: ground
    type: filters.ground_patch
    inputs: {cloud: source.cloud}
  - name: cluster
    type: clustering.adaptive
    inputs: {cloud: ground.cloud}
    params: {min_points: 5, max_points: 30000}
  - name: segmentation
    type: eval.segmentation
    inputs: {clusters: cluster.clusters, truth: source.truth}
