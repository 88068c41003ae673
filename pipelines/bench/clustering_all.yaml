schema: pnlidar.pipeline/v1
name: clustering-all
description: >
  The paper's Fig. 14: the four clusterers, each with its own ground removal, and the PCL
  reference of the adaptive clusterer, on the same frames of the stationary atrium (the
  paper used the first 2,500 scans). Compare them in timings.json / frame_times.csv, or with
  tools/segmentation_report.py fig14.
seed: 42
frames: 2500
stages:
  - name: source
    type: sources.simulator
    params: {scenario: ../scenarios/atrium_stationary.yaml}
  - name: ground_z
    type: filters.ground_z
    inputs: {cloud: source.cloud}
    params: {z_min: -0.8}
  - name: ground_gpf
    type: filters.ground_gpf
    inputs: {cloud: source.cloud}
  - name: ground_angle
    type: filters.ground_angle
    inputs: {cloud: source.cloud}
    params: {angle_deg: 7}
  - name: adaptive
    type: clustering.adaptive
    inputs: {cloud: ground_z.cloud}
  - name: adaptive_pcl
    type: clustering.adaptive
    inputs: {cloud: ground_z.cloud}
    params: {implementation: pcl}
  - name: euclidean
    type: clustering.euclidean
    inputs: {cloud: ground_z.cloud}
    params: {tolerance: 0.5}
  - name: run
    type: clustering.run
    inputs: {cloud: ground_gpf.cloud}
    params: {min_points: 2}
  - name: depth
    type: clustering.depth
    inputs: {cloud: ground_angle.cloud}
    params: {angle_deg: 10}
  - name: seg_adaptive
    type: eval.segmentation
    inputs: {clusters: adaptive.clusters, truth: source.truth}
  - name: seg_euclidean
    type: eval.segmentation
    inputs: {clusters: euclidean.clusters, truth: source.truth}
  - name: seg_run
    type: eval.segmentation
    inputs: {clusters: run.clusters, truth: source.truth}
  - name: seg_depth
    type: eval.segmentation
    inputs: {clusters: depth.clusters, truth: source.truth}
