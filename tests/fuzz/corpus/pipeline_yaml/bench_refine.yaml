schema: pnlidar.pipeline/v1
name: refine
description: >
  The four clusterers of Table 4, each with its own ground removal as in Fig. 14, with and
  without clustering.refine, on the same 2,500 scans of the crowded stationary atrium.
  seg_<clusterer> scores the clusterer alone, seg_<clusterer>_refined the same clusters after
  refine_<clusterer>. Stage times (timings.json, frame_times.csv) put the refinement's cost
  next to each clusterer's own. tools/segmentation_report.py table reads the results.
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
  - name: refine_adaptive
    type: clustering.refine
    inputs: {clusters: adaptive.clusters}
  - name: refine_euclidean
    type: clustering.refine
    inputs: {clusters: euclidean.clusters}
  - name: refine_run
    type: clustering.refine
    inputs: {clusters: run.clusters}
  - name: refine_depth
    type: clustering.refine
    inputs: {clusters: depth.clusters}
  - name: seg_adaptive
    type: eval.segmentation
    inputs: {clusters: adaptive.clusters, truth: source.truth}
  - name: seg_adaptive_refined
    type: eval.segmentation
    inputs: {clusters: refine_adaptive.clusters, truth: source.truth}
  - name: seg_euclidean
    type: eval.segmentation
    inputs: {clusters: euclidean.clusters, truth: source.truth}
  - name: seg_euclidean_refined
    type: eval.segmentation
    inputs: {clusters: refine_euclidean.clusters, truth: source.truth}
  - name: seg_run
    type: eval.segmentation
    inputs: {clusters: run.clusters, truth: source.truth}
  - name: seg_run_refined
    type: eval.segmentation
    inputs: {clusters: refine_run.clusters, truth: source.truth}
  - name: seg_depth
    type: eval.segmentation
    inputs: {clusters: depth.clusters, truth: source.truth}
  - name: seg_depth_refined
    type: eval.segmentation
    inputs: {clusters: refine_depth.clusters, truth: source.truth}
