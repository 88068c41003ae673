schema: pnlidar.pipeline/v1
name: adaptive-range
description: >
  The paper's Fig. 12: adaptive clustering time against the maximum range considered. Run
  with --set cluster.max_range=R for R = 2, 5, ... (tools/segmentation_report.py fig12 does it).
seed: 42
frames: 500
stages:
  - name: source
    type: sources.simulator
    params: {scenario: ../scenarios/atrium_stationary.yaml}
  - name: ground
    type: filters.ground_z
    inputs: {cloud: source.cloud}
    params: {z_min: -0.8}
  - name: cluster
    type: clustering.adaptive
    inputs: {cloud: ground.cloud}
    params: {max_range: 40}
