schema: pnlidar.pipeline/v1
name: tracking-ukf-gnn
description: >
  The paper's tracker (Sec. 4.2) on the stationary atrium: ground removed below -0.8 m,
  adaptive clustering, clustering.refine, human-size filter (eq. 3), then a constant-velocity UKF per person with
  the polar observation model taken from the sensor's pose, global nearest neighbour
  association (Hungarian) with a 99 % chi-square gate, scored with CLEAR MOT. 600 scans at
  10 Hz. Ablations: --set track.association=greedy, --set track.filter=kalman
  --set track.observation=cartesian.
seed: 42
frames: 600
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
    params: {min_points: 5, max_points: 30000}
  - name: refine
    type: clustering.refine
    inputs: {clusters: cluster.clusters}
  - name: humans
    type: filters.human_size
    inputs: {clusters: refine.clusters}
  - name: track
    type: trackers.ukf
    inputs: {clusters: humans.clusters}
  - name: eval
    type: eval.tracking
    inputs: {tracks: track.tracks, truth: source.truth}
