schema: pnlidar.pipeline/v1
name: segmentation-euclidean
description: >
  Table 4 of the paper, Euclidean clustering row (PCL): ground removed by a z threshold of
  -0.8 m, clusters of 5 to 30,000 points, one tolerance of 0.5 m, on the two-people-crossing
  scene.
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
    type: clustering.euclidean
    inputs: {cloud: ground.cloud}
    params: {tolerance: 0.5, min_points: 5, max_points: 30000}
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
