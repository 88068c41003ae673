// The plugin experts_trajectory: the P-N experts and the no-expert baseline.

#include "expert_stages.h"
#include "places_stage.h"
#include "pnlidar/plugin.h"
#include "random_stage.h"

PNLIDAR_PLUGIN(experts_trajectory, "P-N experts on tracked trajectories (Yan et al. 2020, Sec. 5.2) random negatives and still places") {
  registrar.add<pnlidar::plugins::trajectory::PositiveExpertStage>("experts.p");
  registrar.add<pnlidar::plugins::trajectory::NegativeExpertStage>("experts.n");
  registrar.add<pnlidar::plugins::trajectory::RandomNegativesStage>("experts.random");
  registrar.add<pnlidar::plugins::trajectory::StillPlacesStage>("experts.still_places");
}
