#include "sim_agents/camera_model.h"

#include <algorithm>
#include <cmath>

namespace swarm::sim {

double MisrecognitionProbability(const CameraSpec& spec, double lux, double distance_m) {
  double lux_eff = lux;
  if (spec.close_range_m > 0.0 && distance_m < spec.close_range_m) {
    lux_eff = lux * std::max(0.0, distance_m) / spec.close_range_m;
  }
  if (lux_eff <= 0.0) return 1.0;
  return 1.0 / (1.0 + std::pow(lux_eff / spec.p50_lux, spec.exponent));
}

wire::CameraClass CameraAnswer(const CameraSpec& spec, wire::CameraClass truth, double distance_m, Rng& rng) {
  using wire::CameraClass;
  if (truth != CameraClass::kRobot && truth != CameraClass::kBoundary) return CameraClass::kNeither;
  const double p = MisrecognitionProbability(spec, spec.lux, distance_m);
  if (!rng.Bernoulli(p)) return truth;
  return truth == CameraClass::kBoundary ? CameraClass::kNeither : CameraClass::kBoundary;
}

}  // namespace swarm::sim
