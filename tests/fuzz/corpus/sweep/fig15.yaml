schema: pnlidar.sweep/v1
name: fig15
description: >
  Fig. 15 of the paper: online learning with the P-N experts, online learning without them
  (random negatives), and the offline SVM, on the same 50 held-out scans of atrium_stationary,
  five seeds each. For the online runs, learning.summary compares the first round (5 + 5
  labels) with the model in use at the end.
pipelines:
  - {name: online, path: ../learning/online_stationary.yaml}
  - {name: no_experts, path: ../learning/no_experts.yaml}
  - {name: offline, path: ../learning/offline_fidgeting.yaml}
axes:
  seed: [1, 2, 3, 4, 5]
metrics:
  - learning.summary.initial_ap
  - learning.summary.final_ap
  - learning.summary.gain
  - learning.overall.p_precision
  - learning.overall.n_precision
  - classification.ap
