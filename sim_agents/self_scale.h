// Self-scale error of batch-mode robots, measured as the ground station
// does (swarm::analysis::AlignRobot on the recorded truth and telemetry):
// used by the calibration tool and its test (README, "Calibration").
#pragma once

#include <vector>

#include "sim_agents/sim_spec.h"

namespace swarm::sim {

struct SelfScale {
  double scale = 0.0;           // Sim(2) s: > 1 means believed distances are longer
  double extent_ratio_x = 0.0;  // believed / true extent along arena x (Table 4-3)
  double extent_ratio_y = 0.0;
  double ate_rmse_m = 0.0;
  bool ok = false;              // alignment succeeded
};

// Runs `spec` in batch mode and aligns every robot's telemetry to its truth.
std::vector<SelfScale> MeasureSelfScale(const SimSpec& spec);

// The Table 4-3 scene: `robots` robots in a 0.75 m x 1 m arena for
// `duration_s`, thesis controller defaults, the spec's default error model.
SimSpec Table43Spec(int robots, uint64_t seed, double duration_s = 480.0);

}  // namespace swarm::sim
