schema: pnlidar.pipeline/v1
extends: learning/online_stationary.yaml
name: demo
description: >
  The README's demo: online learning on the built-in VLP-16 simulator (paper Sec. 7.3.1). The
  human classifier starts from 5 labelled people and 5 labelled background clusters, then
  learns from its own tracker through the P-N experts for 12 simulated minutes, retrained every
  100 new positives and 100 new negatives. Every round's model is scored on 50 held-out scans;
  tools/demo.sh prints the rounds and how far the last classifier beats the first.
  pipelines/segmentation/four_clusterers.yaml is the segmentation demo (Table 4).
