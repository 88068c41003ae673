schema: pnlidar.pipeline/v1
extends: /
