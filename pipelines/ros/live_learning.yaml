schema: pnlidar.pipeline/v1
name: ros-live-learning
description: >
  The paper's online learning live in ROS 1: as pipelines/ros/live.yaml, but the classifier
  learns while the robot runs. It starts from the labelled samples in PNLIDAR_SEED_SAMPLES (a
  LIBSVM file with its .json sidecar, e.g. from sinks.samples or experts.truth; 5 people and 5
  background clusters are enough; default: those `pnlidar run pipelines/ros/train_model.yaml -o
  runs/ros_model` keeps in runs/ros_model/samples), then from its own tracker through the P-N experts, retrained
  every 100 new positives and 100 new negatives. With ~output set, every model and sample is
  saved there, and a restarted node continues from them (~resume, on by default).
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
  - name: track
    type: trackers.ukf
    inputs: {clusters: candidates.clusters, detections: classify.detections}
  - name: p_expert
    type: experts.p
    inputs: {tracks: track.tracks, detections: classify.detections}
  - name: n_expert
    type: experts.n
    inputs: {tracks: track.tracks, detections: classify.detections}
  - name: learner
    type: learning.batch
    inputs: {positive: p_expert.samples, negative: n_expert.samples}
    params: {samples: "${PNLIDAR_SEED_SAMPLES:-../../runs/ros_model/samples/learner.libsvm}", initial_positives: 5, initial_negatives: 5,
             round_positives: 100, round_negatives: 100, max_rounds: 1000}
  - name: publish
    type: sinks.ros
    inputs: {cloud: ground.cloud, clusters: candidates.clusters, detections: classify.detections,
             tracks: track.tracks, people: track.people}
    params: {publish_cloud: true}
