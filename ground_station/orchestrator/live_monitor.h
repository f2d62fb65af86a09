// LiveMonitor: the running trial's clock and coverage, from the samples as
// they arrive, for the stop condition and the live coverage series. Uses the
// analysis library's CoverageGrid, so live and report coverage agree.
//
// Trial time: when every robot is simulated the sim clock is the trial clock
// (telemetry and mocap t_ns are sim ns since START, at any speed factor);
// otherwise truth is placed on the recorder clock (recv_ns - start) and the
// trial time is the largest robot clock (telemetry t_ns, ns since START).
// Thread-safe: the DDS threads feed it, the orchestrator reads it.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "analysis/coverage.h"
#include "idl/wire_types.h"

namespace swarm::orchestrator {

// What the monitor knows at one instant, read under one lock.
struct LiveState {
  double coverage = 0.0;         // C(t) of the coverable area, [0, 1]
  std::optional<double> t95_s;   // trial time the coverage target was reached
  double trial_time_s = 0.0;     // largest trial time seen, s since START (0 before any sample)
  std::map<std::string, uint64_t> telemetry_counts;  // current trial's telemetry samples, per robot
  // When each robot's last telemetry sample arrived, CLOCK_MONOTONIC ns (for
  // the silence watch: a wall clock step must not make robots look silent).
  std::map<std::string, int64_t> last_telemetry_arrival_ns;
};

class LiveMonitor {
 public:
  // `subject_to_robot`: the trial's mocap subjects (others are ignored).
  LiveMonitor(const analysis::ArenaPolygon& arena, const analysis::CoverageOptions& options,
              std::map<std::string, std::string> subject_to_robot, bool shared_sim_clock);

  // Recorder clock of START; samples before it are ignored (pre-trial motion).
  void Start(int64_t start_recv_ns);

  void OnTruth(const wire::MocapPose& truth_W, int64_t recv_ns);  // mocap (world) frame
  void OnTelemetry(const wire::Telemetry& telemetry, int64_t recv_ns);

  LiveState state() const;

 private:
  mutable std::mutex mutex_;
  std::unique_ptr<analysis::CoverageGrid> grid_;
  std::map<std::string, std::string> subject_to_robot_;
  bool shared_;
  int64_t start_recv_ns_ = -1;
  int64_t trial_time_ns_ = 0;
  std::map<std::string, uint64_t> telemetry_counts_;
  std::map<std::string, int64_t> last_telemetry_arrival_ns_;
};

}  // namespace swarm::orchestrator
