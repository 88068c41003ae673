#pragma once

// A saved bird's-eye frame travelling from sources.bev_scenes to sinks.bev (`pnlidar view`):
// a payload type of this plugin alone.

#include "core/bev_scene.h"
#include "pnlidar/payload.h"

namespace pnlidar::plugins {

struct BevScenePayload : Payload {
  PNLIDAR_PAYLOAD("pnlidar.BevScene");
  bev::Scene scene;
  bev::Style style;
};

}  // namespace pnlidar::plugins
