// The vicon_bridge pipelines without DDS: a source (Tracker UDP stream or a
// CSV recording) -> PoseAssembler -> a sink that publishes each MocapPose.
// main.cpp plugs a DDS Writer in as the sink; tests and the benchmark plug in
// their own.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "idl/wire_types.h"
#include "vicon_bridge/csv_replay.h"
#include "vicon_bridge/pose_assembler.h"
#include "vicon_bridge/stream_stats.h"
#include "vicon_bridge/subject_map.h"
#include "vicon_bridge/tracker_packet.h"
#include "vicon_bridge/udp_receiver.h"

namespace swarm::vicon {

using PoseSink = std::function<void(const wire::MocapPose&)>;
using StatsSink = std::function<void(const std::string& key_values)>;

struct UdpBridgeOptions {
  UdpReceiverOptions udp;
  PoseAssemblerOptions poses;
  double stats_period_s = 5.0;   // how often the stats line goes to the StatsSink
  void Validate() const;         // throws std::invalid_argument naming the field
};

class UdpBridge {
 public:
  // Binds the socket (throws std::runtime_error if it cannot).
  UdpBridge(const UdpBridgeOptions& options, SubjectMap subjects, PoseSink sink, StatsSink stats = {});

  // Receives and publishes until `stop_requested()` is true; reports the final stats line.
  void Run(const StopPredicate& stop_requested);
  // Handles at most one datagram, waiting up to timeout_ms. Returns true if one came.
  bool PollOnce(int timeout_ms);
  // Processes one datagram as if received at recv_ns (no socket).
  void HandleDatagram(const std::vector<uint8_t>& bytes, int64_t recv_ns);

  int port() const { return receiver_.port(); }
  const StreamStats& stats() const { return stats_; }
  const AssemblerCounts& assembler_counts() const { return assembler_.counts(); }
  uint64_t sink_calls() const { return sink_calls_; }
  // Final "key=value" line: stream totals plus assembler counts.
  std::string SummaryLine(int64_t now_ns);

 private:
  void MaybeReportStats(int64_t now_ns);

  UdpBridgeOptions options_;
  UdpReceiver receiver_;
  PoseAssembler assembler_;
  StreamStats stats_;
  PoseSink sink_;
  StatsSink stats_sink_;
  ParsedDatagram parsed_;
  std::vector<uint8_t> buffer_;
  std::vector<wire::MocapPose> out_;
  int64_t next_stats_ns_ = 0;
  uint64_t sink_calls_ = 0;
};

struct CsvBridgeResult {
  ReplayResult replay;
  AssemblerCounts counts;
  std::string SummaryLine() const;
};

// Replays `recording` into `sink` through a PoseAssembler at the recording's rate.
CsvBridgeResult ReplayCsvToSink(const CsvRecording& recording, const ReplayOptions& replay, const ReplayClock& clock,
                                SubjectMap subjects, const PoseSink& sink, const StopPredicate& stop_requested = {});

}  // namespace swarm::vicon
