// Batch mode: world and controllers in-process, no DDS, as fast as the CPU
// goes. For sweeps (experiments) and tests. Same dynamics as DDS mode: both
// drive swarm::sim::Simulation.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "idl/wire_types.h"
#include "sim_agents/sim_spec.h"

namespace swarm::sim {

// Every callback is optional. They receive exactly the messages DDS mode
// would publish (MocapPose truth of every robot, Telemetry, RobotEvent,
// AgentStatus with dds_vendor "batch"). The trial is started with
// BatchCommand(spec, START) and stopped with BatchCommand(spec, STOP).
struct BatchCallbacks {
  std::function<void(const wire::MocapPose&)> on_truth;
  std::function<void(const wire::Telemetry&)> on_telemetry;
  std::function<void(const wire::RobotEvent&)> on_event;
  std::function<void(const wire::AgentStatus&)> on_status;
  // Called after every tick with the ticks done so far; true ends the run
  // early (e.g. a coverage stop condition).
  std::function<bool(uint64_t ticks_done)> should_stop;
};

struct BatchResult {
  uint64_t ticks = 0;                   // ticks run
  double sim_time_s = 0.0;              // ticks x 10 ms
  std::vector<wire::Pose2D> truth;      // final true pose per robot, world frame
  std::vector<wire::Pose2D> odom;       // final dead-reckoned pose per robot, own frame
  std::vector<double> true_distance_m;  // distance each body really travelled
  std::vector<double> odom_distance_m;  // distance each controller believes it travelled
};

// Runs spec.duration_s of simulated time (or until should_stop) with the
// spec's controller parameters and seed. Every robot must be BodyKind::kSim.
// Throws std::invalid_argument naming the field for a bad spec.
BatchResult RunBatch(const SimSpec& spec, const BatchCallbacks& callbacks = {});

}  // namespace swarm::sim
