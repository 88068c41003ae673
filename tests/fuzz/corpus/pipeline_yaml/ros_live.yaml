schema: pnlidar.pipeline/v1
name: ros-live
description: >
  People detection and tracking live in ROS 1 (pnlidar_ros, pipelines/ros/pnlidar.launch): scans
  from /velodyne_points (PointCloud2, or raw packets with source.topic set to a VelodyneScan
  topic), the paper's segmentation and features with the refinement stage, an SVM loaded from
  pnlidar_ros's ~model (train one with pipelines/ros/train_model.yaml), the UKF tracker following every
  cluster and confirming people by the classifier's votes, and everything published for RViz by
  sinks.ros: /pnlidar/markers and /pnlidar/people. A robot that moves sets source.pose to tf (or
  odometry). Without a model the tracks are published, no people.
seed: 2020
# A robot goes on after a stage fails on one scan: that scan is skipped, counted and logged.
execution: {deterministic: false, on_error: skip_frame}
stages:
  - name: source
    type: sources.ros
    params: {topic: /velodyne_points, pose: none}
  - name: ground
    type: filters.ground_z
    inputs: {cloud: source.cloud}
    params: {z_min: -0.8}
  - name: cluster
    type: clustering.adaptive
    inputs: {cloud: ground.cloud}
  - name: refine
    type: clustering.refine
    inputs: {clusters: cluster.clusters}
  - name: candidates
    type: filters.human_size
    inputs: {clusters: refine.clusters}
  - name: features
    type: features.cluster
    inputs: {clusters: candidates.clusters}
    params: {set: [f1, f2, f3, f4, f8, f9, f10]}
  - name: classify
    type: classifiers.svm
    inputs: {features: features.features}
    params: {save_models: false}   # the model: pnlidar_ros ~model, or --set classify.model=<file>
  - name: track
    type: trackers.ukf
    inputs: {clusters: candidates.clusters, detections: classify.detections}
  - name: publish
    type: sinks.ros
    inputs: {cloud: ground.cloud, clusters: candidates.clusters, detections: classify.detections,
             tracks: track.tracks, people: track.people}
    params: {publish_cloud: true}
