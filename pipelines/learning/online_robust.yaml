schema: pnlidar.pipeline/v1
extends: online_still_negatives.yaml
name: learning-online-robust
description: >
  The stationary robot's online learning with the experts' rules and the gate that measured
  best (docs/learning.md, "Still by its views"). N-expert: a negative only from a track watched
  for 60 s since its birth, every view of which fits within its largest (the union of its boxes
  at most 5 cm wider or deeper than the largest single one), so that still objects partly hidden
  by walkers qualify and a person who shifts their weight does not. P-expert: every cluster of a
  human-like trajectory, not only those the classifier missed. The learner keeps every 4th
  track out of training, and a retrained model replaces the one in use only if its mean
  log-likelihood on those tracks' long-evidence samples and the hand labels is no worse.
  Nothing reads the truth. For the paper's experts and no gate: online_stationary.yaml.
set:
  - n_expert.still_radius=0
  - n_expert.still_extent_margin=0.05
  - p_expert.require_human=false
  - learner.validation=true
  - classify.gate_score=log_likelihood
