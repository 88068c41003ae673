schema: pnlidar.pipeline/v1
extends: offline_svm.yaml
name: fig16-f1-f4_f8-f10
description: >
  Fig. 16 of the paper: the paper's set with the slice distance (f1-f4, f8-f10; 71 dimensions), trained and tested exactly as offline_svm.yaml.
set:
  - "features.set=[f1, f2, f3, f4, f8, f9, f10]"
