schema: pnlidar.pipeline/v1
extends: table5_every5.yaml
name: learning-table5-every10
description: Table 5, retraining every 10 positives and 10 negatives.
set:
  - learner.round_positives=10
  - learner.round_negatives=10
