#include "pcd_stages.h"
#include "pnlidar/plugin.h"

PNLIDAR_PLUGIN(io_pcd, "PCD files and L-CAS labels: sources.pcd and sinks.pcd") {
  registrar.add<pnlidar::plugins::PcdSource>("sources.pcd");
  registrar.add<pnlidar::plugins::PcdSink>("sinks.pcd");
}
