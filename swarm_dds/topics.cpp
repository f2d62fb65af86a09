// The topic table of docs/design.md (section 4, "Topics"). Every QoS decision of the system is here.
#include "swarm_dds/topics.h"

#include <stdexcept>
#include <string>

namespace swarm::dds {
namespace {

constexpr int64_t kMs = 1'000'000;

// Ground station -> agents. Late joiners (an agent started after PREPARE) must
// still get the current command: transient-local, last one per trial.
constexpr QosSpec kTrialQos{Reliability::kReliable, Durability::kTransientLocal,
                            History::kKeepLast, 1, 0, 100 * kMs};

// Agent presence. A killed agent must be seen as lost within ~1 s (the ground
// station must report it within 2 s): automatic liveliness with a 1 s lease.
constexpr QosSpec kStatusQos{Reliability::kReliable, Durability::kTransientLocal,
                             History::kKeepLast, 1, 1000 * kMs, 100 * kMs};

// 100 Hz per robot from the control loop. Best effort so a slow or lost reader
// never makes Write() wait; a gap in `seq` shows a loss. The depth lets a
// reader absorb a short burst per robot without dropping.
constexpr QosSpec kTelemetryQos{Reliability::kBestEffort, Durability::kVolatile,
                                History::kKeepLast, 16, 0, 0};

// Controller events feed the analysis (collision counts, escape times): none
// may be lost. Reliable keep-all; Write() waits up to 1 s for history space
// (events are rare, so this only happens if a reader is stuck). Transient-
// local with the last kEventsDurableDepth per robot: a recorder that matches
// late (or matches again after a partition, or is resumed after a crash)
// still gets the trial's earlier events; it drops the ones it already has by
// (robot_id, trial_id, seq).
constexpr int32_t kEventsDurableDepth = 10'000;
constexpr QosSpec kEventsQos{Reliability::kReliable, Durability::kTransientLocal, History::kKeepAll,
                             1, 0, 1000 * kMs, kEventsDurableDepth};

// Ground truth at the mocap rate (100-300 Hz): only the newest pose matters.
constexpr QosSpec kMocapQos{Reliability::kBestEffort, Durability::kVolatile, History::kKeepLast,
                            8, 0, 0};

// Virtual IR for real robots in mixed trials: a stream where the newest wins.
constexpr QosSpec kVirtualIrQos{Reliability::kBestEffort, Durability::kVolatile,
                                History::kKeepLast, 4, 0, 0};

// Remote sim body: world and agent run in lock step, so every frame and every
// command must arrive, in order; keep-last bounds memory if one side stalls.
constexpr QosSpec kBodyQos{Reliability::kReliable, Durability::kVolatile, History::kKeepLast, 32,
                           0, 100 * kMs};

const TopicInfo kTopics[] = {
    {TopicId::kTrial, "swarm/trial", "swarm::msg::TrialCommand", kTrialQos},
    {TopicId::kStatus, "swarm/status", "swarm::msg::AgentStatus", kStatusQos},
    {TopicId::kTelemetry, "swarm/telemetry", "swarm::msg::Telemetry", kTelemetryQos},
    {TopicId::kEvents, "swarm/events", "swarm::msg::RobotEvent", kEventsQos},
    {TopicId::kMocap, "mocap/pose", "swarm::msg::MocapPose", kMocapQos},
    {TopicId::kVirtualIr, "sim/virtual_ir", "swarm::msg::VirtualProximity", kVirtualIrQos},
    {TopicId::kBodySensors, "sim/body_sensors", "swarm::msg::BodySensors", kBodyQos},
    {TopicId::kBodyCommand, "sim/body_command", "swarm::msg::BodyCommand", kBodyQos},
};

}  // namespace

const TopicInfo& Topic(TopicId id) {
  for (const TopicInfo& t : kTopics) {
    if (t.id == id) return t;
  }
  throw std::invalid_argument("swarm_dds: unknown TopicId " + std::to_string(static_cast<int>(id)));
}

QosSpec ReaderQos(TopicId id, const ReaderOptions& options) {
  QosSpec qos = Topic(id).qos;
  if (options.keep_all) qos.history = History::kKeepAll;
  if (options.best_effort) qos.reliability = Reliability::kBestEffort;
  return qos;
}

QosSpec WriterQos(TopicId id, bool batching) {
  QosSpec qos = Topic(id).qos;
  if (batching && qos.history == History::kKeepLast && qos.depth < kBatchingWriterDepth) {
    qos.depth = kBatchingWriterDepth;
  }
  return qos;
}

}  // namespace swarm::dds
