#include "kitti_stages.h"
#include "pnlidar/plugin.h"

PNLIDAR_PLUGIN(io_kitti, "KITTI object benchmark: sources.kitti and sinks.kitti_labels") {
  registrar.add<pnlidar::plugins::KittiSource>("sources.kitti");
  registrar.add<pnlidar::plugins::KittiLabelSink>("sinks.kitti_labels");
}
