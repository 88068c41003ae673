schema: pnlidar.pipeline/v1
extends: people.yaml
name: tracking-people-bev
description: >
  people.yaml drawn from above (sinks.bev): the non-ground points by height, the human-size
  clusters, the SVM's detections checked against the labels (green: a person; red: not one;
  yellow: a person it missed), and the people tracks with their ids, trails and velocities.
  A PNG every 10 tracked scans and an MP4 of them, in <output>/bev/; the people tracks in
  MOTChallenge and KITTI-tracking text (<output>/tracks/) and the detections as KITTI results
  (<output>/results/).
stages:
  - name: bev
    type: sinks.bev
    inputs: {cloud: ground.cloud, clusters: humans.clusters, detections: classify.detections,
             truth: source.truth, tracks: track.people}
    params: {format: both, every: 10, title: atrium, sequence_range: [7200, -1]}
  # The same run in the formats outside tools read: the people tracks as MOTChallenge and
  # KITTI-tracking text, the detections as KITTI results with P(human) as the score.
  - name: export_tracks
    type: sinks.tracks
    inputs: {tracks: track.people}
  - name: export_detections
    type: sinks.kitti_labels
    inputs: {detections: classify.detections}
    params: {dir: results}
