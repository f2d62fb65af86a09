// The rows LogWriter queues: what each Append / Write* / Mark* call copies
// for the writer thread (log_writer.h), and what LogTables writes
// (log_tables.h). Internal to the log. Times are ns; which clock each is on
// is the LogWriter method's.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "idl/wire_types.h"
#include "spec/trial_info.h"
#include "spec/trial_spec.h"

namespace swarm::log {

// Receive-side times of one sample, both ns.
struct RecvTimes {
  int64_t recv_ns = 0;  // recorder clock (CLOCK_REALTIME)
  int64_t src_ns = 0;   // DDS source timestamp, 0 if unknown
};

// One row of `alignment`: a robot's trajectory alignment result.
struct AlignmentResult {
  std::string robot_id;
  std::string source;  // 'live' | 'report'
  double scale = 0, extent_ratio_x = 0, extent_ratio_y = 0, ate_rmse_m = 0, drift_per_m = 0;
  int64_t pairs = 0;
};

namespace queued {

template <typename T>
struct Sample {
  T msg;
  RecvTimes times;
};
struct Trial {
  spec::TrialInfo info;
  int64_t created_ns;
};
struct Start {
  int64_t start_ns;
};
struct Stop {
  int64_t stop_ns;
  std::string reason;
};
struct MissingStops {
  std::vector<std::string> robot_ids;  // empty: none
};
struct Slot {
  std::string robot_id;
  spec::SlotMode slot;
  std::string mocap_subject;
};
struct Lost {
  std::string robot_id;
  int64_t t_ns, recv_ns;
  std::string detail;
};
struct Kind {
  std::string robot_id, kind, mocap_subject;
  int64_t t_ns, recv_ns;
  std::string reason, handover_detail;  // detail empty: no HANDOVER event
};
struct Coverage {
  std::string source;
  double t_s, coverage;
  int64_t recv_ns;
};
struct Alignment {
  AlignmentResult a;
  int64_t recv_ns;
};
struct Metric {
  std::string name, robot_id;
  double value;
  int64_t recv_ns;
};

// Trial is boxed: it is several times larger than a sample, and every
// queued row takes the size of the largest alternative.
using Row = std::variant<Sample<wire::Telemetry>, Sample<wire::MocapPose>, Sample<wire::RobotEvent>,
                         Sample<wire::AgentStatus>, Sample<wire::TrialCommand>, std::unique_ptr<Trial>, Start,
                         Stop, MissingStops, Slot, Lost, Kind, Coverage, Alignment, Metric>;

}  // namespace queued
}  // namespace swarm::log
