schema: pnlidar.pipeline/v1
name: segmentation-adaptive
description: >
  Table 4 of the paper, "current paper" row: ground removed by a z threshold of -0.8 m,
  clusters of 5 to 30,000 points, adaptive tolerance from nested rings (d* = 2 r tan(1 deg),
  0.1 m steps), on the two-people-crossing scene (172 scans at 10 Hz).
seed: 42
stages:
  - name: source
    type: sources.simulator
    params: {scenario: ../scenarios/two_people_crossing.yaml}
  - name: ground
    type: filters.ground_z
    inputs: {cloud: source.cloud}
    params: {z_min: -0.8}
  - name: cluster
    type: clustering.adaptive
    inputs: {cloud: ground.cloud}
    params: {min_points: 5, max_points: 30000}
  - name: segmentation
    type: eval.segmentation
    inputs: {clusters: cluster.clusters, truth: source.truth}
  # The same clusters repaired by clustering.refine (people split from what stands beside
  # them, floor residue removed, pieces of one person joined), scored the same way.
  - name: refine
    type: clustering.refine
    inputs: {clusters: cluster.clusters}
  - name: segmentation_refined
    type: eval.segmentation
    inputs: {clusters: refine.clusters, truth: source.truth}
