schema: pnlidar.pipeline/v1
extends: online_stationary.yaml
name: learning-online-still-negatives
description: >
  online_stationary.yaml with the N-expert's still-since-birth rule (docs/learning.md, issue 13):
  a negative only from a track watched for 60 s since its birth, every position within 0.1 m of
  its first, one sample a second, every cluster of such a track. Its negatives are right in every
  round of every seed measured (P- = 1.00), where the paper's eq. 13 also takes still people.
  The SVM still chooses C and gamma by cross validation every round, which is what makes the
  rounds' AP swing (docs/learning.md). With a moving robot the rule gives almost no negatives.
set:
  - n_expert.still_lifetime=60
  - n_expert.still_radius=0.1
  - n_expert.min_sample_interval=1.0
  - n_expert.require_human=false
