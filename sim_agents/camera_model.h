// Camera classification model: what the front camera answers when the
// controller asks, given what is really in front of the robot.
//
// The misrecognition probability is a logistic curve in log illuminance,
// p(L) = 1 / (1 + (L / p50_lux)^exponent), through thesis Table 4-2's pooled
// rates (27/92 = 29.3 % at 310 lux, 55/119 = 46.2 % at 147 lux), and rises at
// close range, where the target fills the image and darkens it:
// L_eff = lux * min(1, distance / close_range_m).
#pragma once

#include "idl/wire_types.h"
#include "sim_agents/rng.h"
#include "sim_agents/sim_spec.h"

namespace swarm::sim {

// Probability of a wrong answer at `lux` for a target `distance_m` away.
double MisrecognitionProbability(const CameraSpec& spec, double lux, double distance_m);

// The camera's answer for a true class (kRobot, kBoundary or kNeither when
// nothing is in range). A misrecognised boundary reads as kNeither (no blue
// seen: thesis §5, "close detection of boundary is not recognized as the
// colour blue"), a misrecognised robot as kBoundary; kNeither is always right.
wire::CameraClass CameraAnswer(const CameraSpec& spec, wire::CameraClass truth, double distance_m, Rng& rng);

}  // namespace swarm::sim
