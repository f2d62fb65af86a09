#include "vicon_bridge/bridge.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/clock.h"

namespace swarm::vicon {

void UdpBridgeOptions::Validate() const {
  udp.Validate();
  poses.Validate();
  if (!(stats_period_s > 0.0) || !std::isfinite(stats_period_s)) {
    throw std::invalid_argument("--stats-period: must be a positive number of seconds");
  }
}

UdpBridge::UdpBridge(const UdpBridgeOptions& options, SubjectMap subjects, PoseSink sink, StatsSink stats)
    : options_((options.Validate(), options)),
      receiver_(options.udp),
      assembler_(options.poses, std::move(subjects)),
      sink_(std::move(sink)),
      stats_sink_(std::move(stats)) {
  buffer_.reserve(UdpReceiver::kMaxDatagramBytes);
}

void UdpBridge::HandleDatagram(const std::vector<uint8_t>& bytes, int64_t recv_ns) {
  ParseTrackerDatagram(bytes, parsed_);
  stats_.OnDatagram(parsed_, bytes.size(), recv_ns);
  if (parsed_.error != DatagramError::kNone) return;
  out_.clear();
  assembler_.AddObjects(parsed_.frame_number, parsed_.objects, out_);
  for (const wire::MocapPose& pose : out_) {
    sink_(pose);
    ++sink_calls_;
  }
}

bool UdpBridge::PollOnce(int timeout_ms) {
  int64_t recv_ns = 0;
  const bool got = receiver_.Receive(buffer_, recv_ns, timeout_ms);
  if (got) HandleDatagram(buffer_, recv_ns);
  MaybeReportStats(common::RealtimeNowNs());
  return got;
}

void UdpBridge::MaybeReportStats(int64_t now_ns) {
  if (next_stats_ns_ == 0) {
    next_stats_ns_ = now_ns + static_cast<int64_t>(options_.stats_period_s * 1e9);
    stats_.TakeWindow(now_ns);
    return;
  }
  if (now_ns < next_stats_ns_) return;
  next_stats_ns_ = now_ns + static_cast<int64_t>(options_.stats_period_s * 1e9);
  const StreamWindow window = stats_.TakeWindow(now_ns);
  if (stats_sink_) stats_sink_(StreamStats::Format(stats_.totals(), window));
}

void UdpBridge::Run(const StopPredicate& stop_requested) {
  while (!stop_requested()) PollOnce(100);
  if (stats_sink_) stats_sink_(SummaryLine(common::RealtimeNowNs()));
}

std::string UdpBridge::SummaryLine(int64_t now_ns) {
  const StreamWindow window = stats_.TakeWindow(now_ns);
  const AssemblerCounts& c = assembler_.counts();
  char buf[256];
  std::snprintf(buf, sizeof buf, " published=%llu occluded_zero=%llu occluded_absent=%llu filtered=%llu",
                static_cast<unsigned long long>(c.published), static_cast<unsigned long long>(c.occluded_zero),
                static_cast<unsigned long long>(c.occluded_absent), static_cast<unsigned long long>(c.filtered));
  return "final " + StreamStats::Format(stats_.totals(), window) + buf;
}

std::string CsvBridgeResult::SummaryLine() const {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "final frames=%llu published=%llu occluded=%llu filtered=%llu max_lateness_ms=%.3f stopped=%d",
                static_cast<unsigned long long>(replay.frames_played), static_cast<unsigned long long>(counts.published),
                static_cast<unsigned long long>(counts.occluded_zero + counts.occluded_absent + counts.occluded_flagged),
                static_cast<unsigned long long>(counts.filtered), static_cast<double>(replay.max_lateness_ns) * 1e-6,
                replay.stopped ? 1 : 0);
  return buf;
}

CsvBridgeResult ReplayCsvToSink(const CsvRecording& recording, const ReplayOptions& replay, const ReplayClock& clock,
                                SubjectMap subjects, const PoseSink& sink, const StopPredicate& stop_requested) {
  PoseAssemblerOptions pose_options;
  pose_options.frame_rate_hz = recording.frame_rate_hz;
  // A CSV row names every subject, occluded ones with empty cells.
  pose_options.report_absent_as_occluded = false;
  PoseAssembler assembler(pose_options, std::move(subjects));
  std::vector<wire::MocapPose> out;
  CsvBridgeResult result;
  result.replay = ReplayCsv(
      recording, replay, clock,
      [&](const CsvFrame& frame) {
        out.clear();
        assembler.AddObjects(frame.frame_number, frame.objects, out, &frame.occluded);
        for (const auto& pose : out) sink(pose);
      },
      stop_requested);
  result.counts = assembler.counts();
  return result;
}

}  // namespace swarm::vicon
