schema: pnlidar.pipeline/v1
extends: people.yaml
name: tracking-people-bev
description: >
  people.yaml drawn from above (sinks.bev): the non-ground points by height, the human-size
  clusters, the SVM's detections checked against the labels (green: a person; red: not one;
  yellow: a person it missed), and the people tracks with their ids, trails and velocities.
  A PNG every 10 tracked scans and an MP4 of all of them, in <output>/bev/.
stages:
  - name: bev
    type: sinks.bev
    inputs: {cloud: ground.cloud, clusters: humans.clusters, detections: classify.detections,
             truth: source.truth, tracks: track.people}
    params: {format: both, every: 10, title: atrium, sequence_range: [7200, -1]}
