// The topic table of docs/design.md (section 4, "Topics"). defined once: name, wire type and QoS.
//
// Both backends build their vendor QoS from these vendor-neutral descriptions,
// so a QoS change is made here and nowhere else.
#pragma once

#include <cstdint>
#include <string_view>

#include "idl/wire_types.h"

namespace swarm::dds {

enum class Reliability { kBestEffort, kReliable };
enum class Durability { kVolatile, kTransientLocal };
enum class History { kKeepLast, kKeepAll };

struct QosSpec {
  Reliability reliability = Reliability::kBestEffort;
  Durability durability = Durability::kVolatile;
  History history = History::kKeepLast;
  int32_t depth = 1;                  // per instance, for kKeepLast
  int64_t liveliness_lease_ns = 0;    // 0 = infinite (no liveliness contract)
  // Reliable only: how long Write() may wait for history space (kKeepAll)
  // before it gives up and returns false.
  int64_t max_blocking_ns = 100'000'000;
  // kTransientLocal only: samples per instance a writer keeps for readers
  // that match late (0: what the history keeps). A keep-all writer keeps its
  // unacknowledged samples whatever this says.
  int32_t durable_depth = 0;
  bool operator==(const QosSpec&) const = default;
};

// Identifies a topic (and so its wire type) to the backends.
enum class TopicId {
  kTrial,
  kStatus,
  kTelemetry,
  kEvents,
  kMocap,
  kVirtualIr,
  kBodySensors,
  kBodyCommand,
};

struct TopicInfo {
  TopicId id;
  std::string_view name;       // DDS topic name, part of the contract
  std::string_view type_name;  // wire type name, "swarm::msg::X" for both vendors
  QosSpec qos;
};

// The table. Rationale for each QoS is in docs/design.md's topic table.
const TopicInfo& Topic(TopicId id);

// The QoS of a reader of `id`: the topic's, with KEEP_ALL history when
// `keep_all` and BEST_EFFORT reliability when `best_effort` (see
// ReaderOptions in participant.h).
QosSpec ReaderQos(TopicId id, bool keep_all, bool best_effort = false);

// The QoS of a writer of `id`: the topic's; with write batching (see
// ParticipantOptions::write_batching) a keep-last writer keeps at least
// kBatchingWriterDepth samples per instance, so the samples of one batch are
// still in the history when they are sent.
constexpr int32_t kBatchingWriterDepth = 256;
QosSpec WriterQos(TopicId id, bool batching);

// Compile-time mapping from a plain value type to its topic.
template <typename T>
struct TopicOf;
template <> struct TopicOf<wire::TrialCommand> { static constexpr TopicId kId = TopicId::kTrial; };
template <> struct TopicOf<wire::AgentStatus> { static constexpr TopicId kId = TopicId::kStatus; };
template <> struct TopicOf<wire::Telemetry> { static constexpr TopicId kId = TopicId::kTelemetry; };
template <> struct TopicOf<wire::RobotEvent> { static constexpr TopicId kId = TopicId::kEvents; };
template <> struct TopicOf<wire::MocapPose> { static constexpr TopicId kId = TopicId::kMocap; };
template <> struct TopicOf<wire::VirtualProximity> { static constexpr TopicId kId = TopicId::kVirtualIr; };
template <> struct TopicOf<wire::BodySensors> { static constexpr TopicId kId = TopicId::kBodySensors; };
template <> struct TopicOf<wire::BodyCommand> { static constexpr TopicId kId = TopicId::kBodyCommand; };

}  // namespace swarm::dds
