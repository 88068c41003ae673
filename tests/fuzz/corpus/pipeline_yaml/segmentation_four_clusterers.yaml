schema: pnlidar.pipeline/v1
name: segmentation-four-clusterers
description: >
  The paper's segmentation experiment (Table 4) on the built-in VLP-16 simulator: one person
  walks from 25 m to 1 m towards the sensor while another crosses at 19 m and then 11 m
  (172 scans). The four clusterers run side by side on the same scans, each with its own
  ground removal, and each is scored person by person.
seed: 42
stages:
  - name: source
    type: sources.simulator
    outputs: {cloud: scan, truth: truth}
    params: {scenario: ../scenarios/two_people_crossing.yaml}
  - name: people
    type: eval.truth_stats
    inputs: {cloud: scan, truth: truth}

  - name: ground_z
    type: filters.ground_z
    inputs: {cloud: scan}
    params: {z_min: -0.8}
  - name: adaptive
    type: clustering.adaptive
    inputs: {cloud: ground_z.cloud}
  - name: euclidean
    type: clustering.euclidean
    inputs: {cloud: ground_z.cloud}
    params: {tolerance: 0.5}

  - name: ground_gpf
    type: filters.ground_gpf
    inputs: {cloud: scan}
  - name: run
    type: clustering.run
    inputs: {cloud: ground_gpf.cloud}

  - name: ground_angle
    type: filters.ground_angle
    inputs: {cloud: scan}
  - name: depth
    type: clustering.depth
    inputs: {cloud: ground_angle.cloud}

  - name: seg_adaptive
    type: eval.segmentation
    inputs: {clusters: adaptive.clusters, truth: truth}
  - name: seg_euclidean
    type: eval.segmentation
    inputs: {clusters: euclidean.clusters, truth: truth}
  - name: seg_run
    type: eval.segmentation
    inputs: {clusters: run.clusters, truth: truth}
  - name: seg_depth
    type: eval.segmentation
    inputs: {clusters: depth.clusters, truth: truth}
