#include "robot_agent/controller/random_walk.h"

#include <algorithm>
#include <cmath>

#include "common/angles.h"

namespace swarm::controller {

double SampleWrappedCauchyRad(double rho, double dead_band_rad, Rng& rng) {
  const double u = rng.UniformOpen01();
  const double theta = 2.0 * std::atan((1.0 - rho) / (1.0 + rho) * std::tan(kPi * (u - 0.5)));
  return std::abs(theta) < dead_band_rad ? 0.0 : theta;
}

double SampleStepLengthM(double lambda_m, double min_m, double max_m, Rng& rng) {
  const double step_m = -lambda_m * std::log(rng.UniformOpen01());
  return std::clamp(step_m, min_m, max_m);
}

}  // namespace swarm::controller
