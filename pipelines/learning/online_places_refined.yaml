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
  baseline is offline_fidgeting_refined.yaml. Nothing reads the truth.
set:
  - candidates.inputs.clusters=refine.clusters
stages:
  - name: refine
    type: clustering.refine
    inputs: {clusters: cluster.clusters}
