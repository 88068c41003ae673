schema: pnlidar.pipeline/v1
extends: learning/online_places.yaml
name: demo
description: >
  The README's demo: online learning on the built-in VLP-16 simulator (paper Sec. 7.3.1). The
  human classifier starts from 5 labelled people and 5 labelled background clusters, then
  learns from its own tracker and the places it sees for 12 simulated minutes, retrained every
  100 new positives and 100 new negatives: the P-expert gives the clusters of walks whose height
  stays consistent, the N-expert (experts.still_places) clusters at places of the floor seen
  unchanged for a minute. A retrained model replaces the one in use only if it scores no worse
  on samples the learner held back; every round's model is scored on 50 held-out scans, and
  tools/demo.sh prints the rounds, the gate's decisions and how far the last classifier beats
  the first. learning/online_stationary.yaml is the paper's experts on the same scans;
  pipelines/segmentation/four_clusterers.yaml is the segmentation demo (Table 4).
