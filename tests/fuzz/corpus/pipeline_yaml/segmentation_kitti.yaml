schema: pnlidar.pipeline/v1
name: segmentation-kitti
description: >
  The segmentation experiment on real KITTI object frames (HDL-64E, sensor 1.73 m above the
  road): the four clusterers with their ground removal, scored on the labelled pedestrians
  and cyclists. Point it at a KITTI object folder (velodyne/, label_2/, calib/) with
  KITTI_ROOT; by default ../shared/data/kitti_object/training beside the repository.
seed: 42
stages:
  - name: source
    type: sources.kitti
    params: {root: "${KITTI_ROOT:-../../../shared/data/kitti_object/training}"}
  - name: ground_z
    type: filters.ground_z
    inputs: {cloud: source.cloud}
    params: {z_min: -1.5}
  - name: adaptive
    type: clustering.adaptive
    inputs: {cloud: ground_z.cloud}
    params: {vertical_resolution_deg: 0.4, max_range: 80}
  - name: euclidean
    type: clustering.euclidean
    inputs: {cloud: ground_z.cloud}
    params: {tolerance: 0.5}
  - name: ground_gpf
    type: filters.ground_gpf
    inputs: {cloud: source.cloud}
    params: {sensor_height: 1.73}
  - name: run
    type: clustering.run
    inputs: {cloud: ground_gpf.cloud}
  - name: ground_angle
    type: filters.ground_angle
    inputs: {cloud: source.cloud}
  - name: depth
    type: clustering.depth
    inputs: {cloud: ground_angle.cloud}
  # Each clusterer's clusters repaired by clustering.refine, with the HDL-64E's geometry
  # (0.4 deg between rings, about 0.09 deg between returns at 10 Hz).
  - name: refine_adaptive
    type: clustering.refine
    inputs: {clusters: adaptive.clusters}
    params: {vertical_resolution_deg: 0.4, azimuth_resolution_deg: 0.09}
  - name: refine_euclidean
    type: clustering.refine
    inputs: {clusters: euclidean.clusters}
    params: {vertical_resolution_deg: 0.4, azimuth_resolution_deg: 0.09}
  - name: refine_run
    type: clustering.refine
    inputs: {clusters: run.clusters}
    params: {vertical_resolution_deg: 0.4, azimuth_resolution_deg: 0.09}
  - name: refine_depth
    type: clustering.refine
    inputs: {clusters: depth.clusters}
    params: {vertical_resolution_deg: 0.4, azimuth_resolution_deg: 0.09}
  - name: seg_adaptive_refined
    type: eval.segmentation
    inputs: {clusters: refine_adaptive.clusters, truth: source.truth}
    params: {classes: [pedestrian, cyclist]}
  - name: seg_euclidean_refined
    type: eval.segmentation
    inputs: {clusters: refine_euclidean.clusters, truth: source.truth}
    params: {classes: [pedestrian, cyclist]}
  - name: seg_run_refined
    type: eval.segmentation
    inputs: {clusters: refine_run.clusters, truth: source.truth}
    params: {classes: [pedestrian, cyclist]}
  - name: seg_depth_refined
    type: eval.segmentation
    inputs: {clusters: refine_depth.clusters, truth: source.truth}
    params: {classes: [pedestrian, cyclist]}
  - name: seg_adaptive
    type: eval.segmentation
    inputs: {clusters: adaptive.clusters, truth: source.truth}
    params: {classes: [pedestrian, cyclist]}
  - name: seg_euclidean
    type: eval.segmentation
    inputs: {clusters: euclidean.clusters, truth: source.truth}
    params: {classes: [pedestrian, cyclist]}
  - name: seg_run
    type: eval.segmentation
    inputs: {clusters: run.clusters, truth: source.truth}
    params: {classes: [pedestrian, cyclist]}
  - name: seg_depth
    type: eval.segmentation
    inputs: {clusters: depth.clusters, truth: source.truth}
    params: {classes: [pedestrian, cyclist]}
