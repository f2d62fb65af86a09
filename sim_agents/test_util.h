// Helpers shared by the sim_agents tests.
#pragma once

#include <string>

#include "sim_agents/sim_spec.h"

namespace swarm::sim::testing {

// A spec whose bodies move exactly as commanded (no drive errors, no noise).
inline SimSpec PerfectSpec(double width_m = 2.0, double height_m = 2.0) {
  SimSpec s;
  s.arena.width_m = width_m;
  s.arena.height_m = height_m;
  s.odometry_error = OdometryErrorSpec::None();
  s.ir.noise_scale = 0.0;
  return s;
}

// "r<i>" (built by appending: GCC 12 warns falsely on "r" + std::to_string(i)).
inline std::string Id(int i, const char* prefix = "r") {
  std::string s = prefix;
  s += std::to_string(i);
  return s;
}

inline RobotSpec Robot(const std::string& id, double x, double y, double yaw) {
  RobotSpec r;
  r.id = id;
  r.start_pose_W = {x, y, yaw};
  return r;
}

// A real robot's body: the world moves it only by SetExternalPose (mocap).
inline RobotSpec RealBody(const std::string& id) {
  RobotSpec r;
  r.id = id;
  r.body = BodyKind::kReal;
  return r;
}

// n robots on a grid in a w x h rectangle, spaced `pitch` apart, yaw varying.
inline void PlaceGrid(SimSpec& s, int n, double pitch) {
  const int cols = static_cast<int>((s.arena.width_m - pitch) / pitch) + 1;
  for (int i = 0; i < n; ++i) {
    const int cx = i % cols;
    const int cy = i / cols;
    s.robots.push_back(Robot(Id(i), pitch * (0.5 + cx) + 0.02, pitch * (0.5 + cy) + 0.02,
                             0.7 * i));
  }
}

}  // namespace swarm::sim::testing
