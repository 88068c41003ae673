schema: pnlidar.pipeline/v1
extends: offline_svm.yaml
name: fig16-f1-f9
description: >
  Fig. 16 of the paper: Kidono et al.'s set (f1-f9, 213 dimensions), trained and tested exactly as offline_svm.yaml.
set:
  - "features.set=[f1, f2, f3, f4, f5, f6, f7, f8, f9]"
