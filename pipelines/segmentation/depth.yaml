schema: pnlidar.pipeline/v1
name: segmentation-depth
description: >
  Table 4 of the paper, depth clustering row (Bogoslavskyi & Stachniss): range-image ground
  removal at 7 deg, clusters of 5 to 30,000 points, angle criterion 10 deg, on the
  two-people-crossing scene.
seed: 42
stages:
  - name: source
    type: sources.simulator
    params: {scenario: ../scenarios/two_people_crossing.yaml}
  - name: ground
    type: filters.ground_angle
    inputs: {cloud: source.cloud}
    params: {angle_deg: 7}
  - name: cluster
    type: clustering.depth
    inputs: {cloud: ground.cloud}
    params: {angle_deg: 10, min_points: 5, max_points: 30000}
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
