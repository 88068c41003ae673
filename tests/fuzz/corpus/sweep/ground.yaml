schema: pnlidar.sweep/v1
name: ground
description: >
  Each ground removal with each clusterer: a z threshold (the paper's), GPF, the ring-angle
  rule and local planes (filters.ground_patch), under adaptive, Euclidean, run-based and depth
  clustering, on the furnished crossing scene and the first 600 scans of the atrium. Each
  clusterer keeps its shipped parameters; the ground stage is swapped by type.
pipelines: [../segmentation/adaptive.yaml]
axes:
  ground:
    z: []
    gpf: [ground.type=filters.ground_gpf]
    angle: [ground.type=filters.ground_angle, ground.angle_deg=7]
    patch: [ground.type=filters.ground_patch]
  clusterer:
    adaptive: []
    euclidean: [cluster.type=clustering.euclidean, cluster.tolerance=0.5]
    run: [cluster.type=clustering.run, cluster.run_threshold=0.5, cluster.merge_threshold=1.0, cluster.min_points=2]
    depth: [cluster.type=clustering.depth, cluster.angle_deg=10]
  scene:
    furnished: [source.scenario=../scenarios/two_people_crossing_furnished.yaml]
    atrium: [source.scenario=../scenarios/atrium_stationary.yaml, source.frames=600]
metrics:
  - segmentation.precision
  - segmentation_refined.precision
  - stages.ground.median_ms
  - stages.cluster.median_ms
