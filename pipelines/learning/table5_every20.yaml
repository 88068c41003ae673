schema: pnlidar.pipeline/v1
extends: table5_every5.yaml
name: learning-table5-every20
description: Table 5, retraining every 20 positives and 20 negatives.
set:
  - learner.round_positives=20
  - learner.round_negatives=20
