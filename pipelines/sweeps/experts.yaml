schema: pnlidar.sweep/v1
name: experts
description: >
  An ablation of the P-N experts' rules (issue 13, docs/learning.md) on online_stationary.yaml:
  the paper's experts (eqs. 10-13); the N-expert's still-since-birth rule (60 s within 0.1 m,
  one sample a second, every cluster of such a track); with it, the P-expert's height
  consistency (0.3 m) and then its agreement with the model in use (P(human) >= 0.05), or its
  carry time (30 s); still by its views (every box within the largest + 0.05 m) instead of the
  radius, alone and with every cluster of a walk as a positive and the likelihood gate
  (online_robust.yaml). The experts' precision and recall over all rounds, the eigenvalues of
  eq. 14, and the first and last rounds' AP on the held-out scans. Three noise seeds.
pipelines: [../learning/online_stationary.yaml]
axes:
  rules:
    paper: []
    still: [n_expert.still_lifetime=60, n_expert.still_radius=0.1, n_expert.min_sample_interval=1.0,
                   n_expert.require_human=false]
    still+height: [n_expert.still_lifetime=60, n_expert.still_radius=0.1, n_expert.min_sample_interval=1.0,
                   n_expert.require_human=false, p_expert.max_height_change=0.3]
    still+height+agree: [n_expert.still_lifetime=60, n_expert.still_radius=0.1, n_expert.min_sample_interval=1.0,
                         n_expert.require_human=false, p_expert.max_height_change=0.3, p_expert.min_probability=0.05]
    still+carry: [n_expert.still_lifetime=60, n_expert.still_radius=0.1, n_expert.min_sample_interval=1.0,
                  n_expert.require_human=false, p_expert.carry_time=30]
    views: [n_expert.still_lifetime=60, n_expert.still_radius=0, n_expert.still_extent_margin=0.05,
            n_expert.min_sample_interval=1.0, n_expert.require_human=false]
    views+walks+gate: [n_expert.still_lifetime=60, n_expert.still_radius=0, n_expert.still_extent_margin=0.05,
                       n_expert.min_sample_interval=1.0, n_expert.require_human=false, p_expert.require_human=false,
                       learner.validation=true, classify.gate_score=log_likelihood]
  seed: [1, 2, 3]
metrics:
  - learning.overall.p_precision
  - learning.overall.p_recall
  - learning.overall.n_precision
  - learning.overall.n_recall
  - learning.overall.lambda1
  - learning.overall.lambda2
  - learning.summary.initial_ap
  - learning.summary.final_ap
  - learning.summary.gain
