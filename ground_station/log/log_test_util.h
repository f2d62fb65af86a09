// Helpers shared by the log tests: a fresh temporary log path and sample rows.
#pragma once

#include <cmath>
#include <filesystem>
#include <string>

#include <unistd.h>

#include "idl/wire_types.h"

namespace swarm::log::testing {

// A path in a fresh temp directory, removed (with WAL/SHM files) on destruction.
class TempLog {
 public:
  explicit TempLog(const std::string& name) {
    dir_ = std::filesystem::temp_directory_path() /
           ("swarm_log_test_" + std::to_string(::getpid()) + "_" + name);
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~TempLog() { std::filesystem::remove_all(dir_); }
  std::string path() const { return (dir_ / "log.db").string(); }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

// "r" + 3 -> "r3" (avoids GCC 12's -Wrestrict false positive on literal + string).
inline std::string Id(const char* prefix, int64_t n) {
  std::string s = prefix;
  s += std::to_string(n);
  return s;
}

inline wire::Telemetry MakeTelemetry(const std::string& robot, uint32_t seq) {
  wire::Telemetry t;
  t.robot_id = robot;
  t.trial_id = "trial";
  t.seq = seq;
  t.t_ns = static_cast<int64_t>(seq) * 10'000'000;
  t.pose = {0.001 * seq, -0.002 * seq, 0.01 * seq};
  t.fsm_state = wire::FsmState::kMoving;
  for (int i = 0; i < 8; ++i) t.ir[i] = static_cast<uint16_t>(100 * i + seq % 7);
  t.wheel_left_m_s = 0.1;
  t.wheel_right_m_s = 0.1;
  t.memory_size = 3;
  t.odom_distance_m = 0.001 * seq;
  t.tick = seq;
  return t;
}

inline wire::MocapPose MakeMocap(const std::string& subject, uint64_t frame) {
  wire::MocapPose m;
  m.subject = subject;
  m.frame = frame;
  m.t_ns = static_cast<int64_t>(frame) * 10'000'000;
  m.x_m = 0.5 + 0.001 * static_cast<double>(frame);
  m.y_m = 0.25;
  m.z_m = 0.02;
  // yaw 0.5 rad about z
  m.qz = std::sin(0.25);
  m.qw = std::cos(0.25);
  return m;
}

}  // namespace swarm::log::testing
