schema: pnlidar.pipeline/v1
extends: online_places.yaml
name: learning-online-places-refined
description: >
  online_places.yaml (the stationary robot's online learning: 5 + 5 hand labels, the still
  places' negatives, the P-expert's height and width rules, the gate) on refined clusters:
  clustering.refine splits people from what stands beside them, takes floor returns out and
  joins the pieces of one person before eq. 3 picks the candidates. Far more people come out
  of the segmentation as a cluster of their own (about 900 of the 1,393 scored in the 50
  held-out scans, against about 550), so the detector finds more of them; the protocol AP,
  over the people that have a cluster, is a little lower, since those are harder. Its offline
  baseline is offline_fidgeting_refined.yaml. The P-expert keeps the 0.3 m and 1.3 it was
  measured with: the 0.2 m and 1.2 of online_places.yaml end lower on refined clusters (mean
  0.920 against 0.924, docs/learning.md). It inherits the escort rule (trolleys beside their
  pushers are no positives: mean 0.924 -> 0.929) but not the width rule, which was not measured
  on refined clusters. Nothing reads the truth.
set:
  - candidates.inputs.clusters=refine.clusters
  - p_expert.max_height_change=0.3
  - p_expert.max_width_ratio=1.3
  - p_expert.max_median_width=0   # measured with escort_distance only (docs/learning.md)
stages:
  - name: refine
    type: clustering.refine
    inputs: {clusters: cluster.clusters}
