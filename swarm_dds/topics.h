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

// How one reader deviates from its topic's QoS, staying compatible with the
// topic's writers (history is not part of matching).
struct ReaderOptions {
  // KEEP_ALL history instead of the topic's keep-last depth: every sample
  // that reaches this reader is handed to on_sample. With keep-last, samples
  // of one instance that arrive together (several in one datagram from a
  // batching writer, or a burst while the callback runs) overwrite each
  // other beyond the depth before the callback takes them. For readers that
  // must record everything (the ground station's recorder); the history's
  // memory is bounded only by how fast the callback returns.
  bool keep_all = false;
  // BEST_EFFORT instead of a reliable topic's RELIABLE: the writer sends
  // once and never repairs for this reader (a reliable writer matches a
  // best-effort reader). For streams where the newest sample replaces a lost
  // one and a late repair is worse than none (the real-time remote body).
  bool best_effort = false;
};

// The QoS of a reader of `id`: the topic's, changed as `options` says.
QosSpec ReaderQos(TopicId id, const ReaderOptions& options = {});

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
