schema: pnlidar.pipeline/v1
extends: offline_svm.yaml
name: fig16-f1-f4_f8_f9
description: >
  Fig. 16 of the paper: the authors' 2017 set (f1-f4, f8, f9; 61 dimensions), trained and tested exactly as offline_svm.yaml.
set:
  - "features.set=[f1, f2, f3, f4, f8, f9]"
