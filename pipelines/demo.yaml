schema: pnlidar.pipeline/v1
name: demo
description: >
  The built-in VLP-16 simulator on the paper's two-people-crossing scene (Table 4): one
  person walks from 25 m to 1 m towards the sensor while another crosses at 19 m and then
  11 m. Reports how many points each person gets by range band. This grows into the
  online-learning demo as the clustering, classification, tracking and learning stages land.
seed: 42
stages:
  - name: source
    type: sources.simulator
    outputs: {cloud: scan, truth: truth}
    params: {scenario: scenarios/two_people_crossing.yaml}
  - name: people
    type: eval.truth_stats
    inputs: {cloud: scan, truth: truth}
