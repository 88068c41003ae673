schema: pnlidar.pipeline/v1
extends: online_stationary.yaml
name: learning-no-experts
description: >
  Fig. 15, middle (Sec. 7.3.2): online learning without the P-N experts' checks. Every cluster on
  a trajectory that meets eqs. 10-12 is a positive, whatever the classifier said, and the
  negatives are random clusters off human-like trajectories, which nobody checks.
set:
  - p_expert.require_human=false
  - n_expert.type=experts.random
