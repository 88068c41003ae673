schema: pnlidar.sweep/v1
name: fig14
description: >
  Fig. 14 of the paper: the time each clusterer takes per VLP-16 scan, as box plots, on the
  crowded atrium (about 23,000 points a scan after ground removal), with and without the
  refinement (stages cluster and refine). One cell at a time, so that cells do not share the
  cores they are timed on: `pnlidar report` draws timing_cluster.png and timing_refine.png.
pipelines:
  - {name: adaptive, path: ../segmentation/adaptive.yaml}
  - {name: euclidean, path: ../segmentation/euclidean.yaml}
  - {name: run, path: ../segmentation/run.yaml}
  - {name: depth, path: ../segmentation/depth.yaml}
axes:
  scene:
    atrium: [source.scenario=../scenarios/atrium_stationary.yaml, source.frames=600]
workers: 1
metrics:
  - stages.cluster.median_ms
  - stages.cluster.p95_ms
  - stages.ground.median_ms
  - stages.refine.median_ms
