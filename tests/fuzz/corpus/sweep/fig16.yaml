schema: pnlidar.sweep/v1
name: fig16
description: >
  Fig. 16 of the paper: the offline SVM (1,000 + 1,000 labelled clusters of atrium_stationary,
  tested on 50 held-out scans) with four feature sets, five seeds each. The seed changes the
  sensor noise, which clusters are labelled and LIBSVM's folds.
pipelines: [../classification/offline_svm.yaml]
axes:
  features:
    paper: ["features.set=[f1, f2, f3, f4, f8, f9, f10]"]
    f1-f7: ["features.set=[f1, f2, f3, f4, f5, f6, f7]"]
    f1-f9: ["features.set=[f1, f2, f3, f4, f5, f6, f7, f8, f9]"]
    f1-f4_f8_f9: ["features.set=[f1, f2, f3, f4, f8, f9]"]
  seed: [1, 2, 3, 4, 5]
metrics:
  - classification.ap
  - classification.f1
  - detection.ap
  - stages.features.median_ms
