schema: pnlidar.pipeline/v1
name: segmentation-run
description: >
  Table 4 of the paper, run clustering row (Zermas et al.): ground plane fitting (N_segs 3,
  N_iter 3, N_LPR 20, Th_seeds 0.4 m, Th_dist 0.2 m), clusters of 2 to 30,000 points, scan
  line run (Th_run 0.5 m, Th_merge 1 m), on the two-people-crossing scene.
seed: 42
stages:
  - name: source
    type: sources.simulator
    params: {scenario: ../scenarios/two_people_crossing.yaml}
  - name: ground
    type: filters.ground_gpf
    inputs: {cloud: source.cloud}
    params: {segments: 3, iterations: 3, lpr_points: 20, seed_threshold: 0.4, distance_threshold: 0.2}
  - name: cluster
    type: clustering.run
    inputs: {cloud: ground.cloud}
    params: {run_threshold: 0.5, merge_threshold: 1.0, min_points: 2, max_points: 30000}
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
