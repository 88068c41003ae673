schema: pnlidar.sweep/v1
name: table4
description: >
  Table 4 of the paper, and past it: the four clusterers, each with the ground removal of its
  shipped pipeline, on the two-people-crossing scene, the same scene furnished (people passing
  beside a bench, a plant, a bin), and the first 1,200 scans of the crowded atrium. Every cell
  scores the clusters as they come out and again after clustering.refine (segmentation and
  segmentation_refined), with the paper's rules and bands. Three noise seeds.
pipelines:
  - {name: adaptive, path: ../segmentation/adaptive.yaml}
  - {name: euclidean, path: ../segmentation/euclidean.yaml}
  - {name: run, path: ../segmentation/run.yaml}
  - {name: depth, path: ../segmentation/depth.yaml}
axes:
  scene:
    crossing: []
    furnished: [source.scenario=../scenarios/two_people_crossing_furnished.yaml]
    atrium: [source.scenario=../scenarios/atrium_stationary.yaml, source.frames=1200]
  seed: [1, 2, 3]
metrics:
  - segmentation.precision
  - segmentation.under_segmented
  - segmentation_refined.precision
  - segmentation_refined.under_segmented
  - stages.cluster.median_ms
  - stages.refine.median_ms
