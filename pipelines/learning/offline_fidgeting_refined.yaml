schema: pnlidar.pipeline/v1
extends: offline_fidgeting.yaml
name: learning-offline-fidgeting-refined
description: >
  The offline baseline of online_places_refined.yaml: offline_fidgeting.yaml (the paper's
  offline SVM, 1,000 labelled people and 1,000 background clusters, the same 50 held-out
  scans) with the refinement it inherits from classification/offline_svm.yaml switched back
  on, so that both segment alike.
set:
  - refine.split=true
  - refine.join=true
  - refine.ground_residue=drop
