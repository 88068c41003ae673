schema: pnlidar.pipeline/v1
extends: online_moving_places.yaml
name: learning-online-moving-places-refined
description: >
  online_moving_places.yaml (the robot driving, the scan matcher's frame, the still places'
  negatives, the AP gate) on refined clusters: clustering.refine before eq. 3, as in
  online_places_refined.yaml. The still places are judged on the unrefined clusters that pass
  eq. 3 (place_candidates), not on the refined ones: the refinement's cuts of a static object
  move as the driving sensor's view of it changes, so a refined piece seldom keeps its
  footprint for the minute a place needs. A refined candidate is on the place of the unrefined
  cluster that holds most of its points. Nothing reads the truth. Measured (docs/learning.md,
  2026-12-25): the places give as many negatives as unrefined ones, but some are people the
  refinement cut from the still object they stood beside (P- down to 0.55 a round), and the
  final AP is lower than with the refined places (mean 0.901 against 0.906). Since the still
  places are judged by side (view_sector, inherited), P- of a run is 0.79-0.90 and the mean
  final AP 0.912 (docs/learning.md, "Still places seen from all round"), below the 0.922 that
  its refined offline SVM sets. online_moving_places.yaml is the pipeline to use.
set:
  - candidates.inputs.clusters=refine.clusters
  - n_expert.inputs.places=place_candidates.clusters
stages:
  - name: refine
    type: clustering.refine
    inputs: {clusters: cluster.clusters}
  - name: place_candidates
    type: filters.human_size
    inputs: {clusters: cluster.clusters}
