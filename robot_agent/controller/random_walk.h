// The correlated random walk's two samplers (thesis §3.1, states 1.a and 2.a).
#pragma once

#include "robot_agent/controller/rng.h"

namespace swarm::controller {

// Wrapped Cauchy turn angle, rad, in (-pi, pi), counter-clockwise positive:
//   theta = 2 atan( (1-rho)/(1+rho) * tan(pi (U - 1/2)) ),  U ~ U(0, 1)
// (thesis eq. of state 1.a). Its mean resultant length E[cos theta] is rho.
// |theta| < dead_band_rad becomes exactly 0 (the thesis's +/-5 deg rule: a
// tiny turn causes more displacement error than it is worth).
double SampleWrappedCauchyRad(double rho, double dead_band_rad, Rng& rng);

// Step length, m: -lambda ln U clamped to [min_m, max_m] (state 2.a; the
// thesis's "decay constant" 15 cm is the exponential's mean lambda).
double SampleStepLengthM(double lambda_m, double min_m, double max_m, Rng& rng);

}  // namespace swarm::controller
