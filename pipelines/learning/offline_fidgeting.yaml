schema: pnlidar.pipeline/v1
extends: ../classification/offline_svm.yaml
name: learning-offline-fidgeting
description: >
  Fig. 15's offline baseline for the online-learning pipelines: the paper's offline SVM
  (1,000 labelled people and 1,000 background clusters, pipelines/classification/offline_svm.yaml)
  on the same atrium as online_stationary.yaml, whose standing and sitting people fidget. Scored
  on the same 50 held-out scans as every online round.
set:
  - source.idle_motion=fidget
  # The online-learning pipelines segment without clustering.refine (docs/segmentation.md),
  # so their offline baseline does too: the refinement inherited from offline_svm.yaml is
  # switched to a pass-through.
  - refine.split=false
  - refine.join=false
  - refine.ground_residue=off
