schema: pnlidar.pipeline/v1
name: classification-samples-kitti
description: >
  Labelled training samples from KITTI object frames (HDL-64E, velodyne/ and label_2/): the
  clusters of human size that overlap a labelled pedestrian (3-D IoU above 0.3, see the
  annotator) are positives, and as many random background clusters of the same frames are negatives (1:1).
  The rows go to <output>/samples.libsvm with its sidecar, for `pnlidar train`. Ground removal
  and clustering are those of pipelines/segmentation/kitti.yaml. Point it at a KITTI object
  folder with KITTI_ROOT; by default ../shared/data/kitti_object/training beside the repository.
seed: 2020
stages:
  - name: source
    type: sources.kitti
    params: {root: "${KITTI_ROOT:-../../../shared/data/kitti_object/training}"}
  - name: ground
    type: filters.ground_z
    inputs: {cloud: source.cloud}
    params: {z_min: -1.5}          # the sensor is 1.73 m above the road
  - name: cluster
    type: clustering.adaptive
    inputs: {cloud: ground.cloud}
    params: {vertical_resolution_deg: 0.4, max_range: 80}
  - name: candidates
    type: filters.human_size
    inputs: {clusters: cluster.clusters}
  - name: features
    type: features.cluster
    inputs: {clusters: candidates.clusters}
    params: {set: [f1, f2, f3, f4, f8, f9, f10]}
  # KITTI object frames are independent scans: every eligible positive is kept. KITTI boxes
  # are drawn around the whole walking figure (a stride makes one 1.2 m long), while the
  # clusterer often leaves the legs in a cluster of their own: the two pedestrians of frames
  # 000000-000005 overlap their labels by an IoU of only 0.32 and 0.30. Hence min_iou 0.3 here,
  # not the 0.5 of simulated or L-CAS data; negatives still overlap no label by more than 0.1.
  - name: annotator
    type: experts.truth
    inputs: {features: features.features, truth: source.truth}
    params: {mode: stream, positives: 1000, negatives: 1000, keep_probability: 1.0, min_iou: 0.3}
  - name: samples
    type: sinks.samples
    inputs: {samples: annotator.samples}
