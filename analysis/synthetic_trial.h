// A synthetic trial log for tests and the benchmark: robots doing a bounded
// random walk in a rectangular arena, with truth (mocap) and distorted dead
// reckoning (telemetry), clock offsets, latency, occlusion and wall-contact
// events. Not a simulator: just known inputs with known answers.
#pragma once

#include <cstdint>
#include <vector>

#include "analysis/samples.h"

namespace swarm::analysis {

struct SyntheticTrialOptions {
  int robots = 5;                 // r1, r2, ...
  double duration_s = 600.0;      // trial time from START
  double mocap_hz = 100.0;        // truth rate, every robot
  double telemetry_hz = 20.0;     // dead-reckoning rate, every robot
  double arena_x_m = 1.5;         // arena [0, arena_x_m] x [0, arena_y_m], mocap frame
  double arena_y_m = 1.0;
  double speed_m_s = 0.1;         // along each straight leg of the walk
  double robot_radius_m = 0.035;  // keeps the walk this far from the walls
  // Dead reckoning distortion: odom = diag(scale_x, scale_y) * (truth in the
  // robot's start frame), the same for every robot.
  double odom_scale_x = 1.0;
  double odom_scale_y = 1.0;
  double occluded_fraction = 0.0;   // mocap frames marked occluded at random
  double misclassify_fraction = 0.0;  // wall contacts classified ROBOT
  // Clocks: mocap t_ns = mocap_epoch_ns + tau; robot k's t_ns = tau - k * robot_start_skew_ns;
  // recv_ns = recorder_start_ns + tau / speed_factor + latency. shared_clock:
  // every source stamps tau (an all-sim trial) and agents are SIM.
  bool shared_clock = false;
  double speed_factor = 1.0;
  int64_t mocap_epoch_ns = 7'000'000'000'000;
  int64_t recorder_start_ns = 1'700'000'000'000'000'000;
  int64_t robot_start_skew_ns = 3'000'000;
  int64_t latency_ns = 2'000'000;  // plus up to 2x this at random
  uint64_t seed = 1;
};

TrialData MakeSyntheticTrial(const SyntheticTrialOptions& options);

}  // namespace swarm::analysis
