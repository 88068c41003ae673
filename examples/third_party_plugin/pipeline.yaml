# The example plugin's pipeline: a source emitting 1, 2, ..., 100 and an evaluator summing
# them. Run it with the plugin on the plugin search path, e.g. from this folder after
# building into ./build:
#
#   PNLIDAR_PLUGIN_PATH=$PWD/build pnlidar run pipeline.yaml --output out
#
# out/metrics.json then holds {"sum": {"kind": "example_sum", "frames": 100, "sum": 5050}}.
# (Nothing here names where the plugin lives, so the same file works with the plugin in a
# build folder, in a folder on PNLIDAR_PLUGIN_PATH, or installed among the built-in ones.)
schema: pnlidar.pipeline/v1
name: example-counter
description: Sums the values of a counter (the third-party plugin example)

stages:
  - name: ticker
    type: example.ticker
    outputs: {value: counts}
    params:
      count: 100
      start: 1
      step: 1

  - name: sum
    type: example.sum
    inputs: {value: counts}
