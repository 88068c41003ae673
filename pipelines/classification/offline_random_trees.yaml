schema: pnlidar.pipeline/v1
extends: offline_svm.yaml
name: classification-offline-random-trees
description: >
  The offline baseline with OpenCV's random trees in place of the SVM: the same samples, features
  and test scans, one line changed.
set:
  - classify.type=classifiers.random_trees
