#include "vicon_bridge/stream_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace swarm::vicon {

void StreamStats::Intervals::Add(double interval_ns) {
  ++n;
  const double delta = interval_ns - mean_ns;
  mean_ns += delta / static_cast<double>(n);
  m2_ns2 += delta * (interval_ns - mean_ns);
  min_ns = n == 1 ? interval_ns : std::min(min_ns, interval_ns);
  max_ns = n == 1 ? interval_ns : std::max(max_ns, interval_ns);
}

void StreamStats::OnDatagram(const ParsedDatagram& d, size_t bytes, int64_t recv_ns) {
  if (!window_.started) window_ = {.started = true, .start_ns = recv_ns, .dropped_at_start = totals_.Dropped()};
  ++totals_.datagrams;
  ++window_.datagrams;
  totals_.bytes += bytes;
  switch (d.error) {
    case DatagramError::kTooShort: ++totals_.rejected_too_short; return;
    case DatagramError::kTruncated: ++totals_.rejected_truncated; return;
    case DatagramError::kNone: break;
  }
  if (d.trailing_bytes > 0) ++totals_.datagrams_with_trailing_bytes;
  if (d.declared_items == 0) ++totals_.empty_datagrams;
  totals_.items_unknown_id += d.drops.unknown_id;
  totals_.items_bad_size += d.drops.bad_object_size;
  totals_.items_bad_name += d.drops.bad_name;
  totals_.items_non_finite += d.drops.non_finite;
  totals_.objects += d.objects.size();

  const uint64_t frame = d.frame_number;
  if (!have_frame_) {
    have_frame_ = true;
  } else if (frame > newest_frame_) {
    const uint64_t skipped = frame - newest_frame_ - 1;
    totals_.frame_gaps += skipped;
    window_.gaps += skipped;
    window_.intervals.Add(static_cast<double>(recv_ns - newest_frame_recv_ns_) /
                          static_cast<double>(frame - newest_frame_));
  } else if (frame == newest_frame_) {
    return;  // another datagram of the current frame
  } else if (newest_frame_ - frame > kFrameResetThreshold) {
    ++totals_.frame_resets;  // Tracker restarted: follow the new numbering
  } else {
    ++totals_.late_datagrams;
    return;
  }
  newest_frame_ = frame;
  newest_frame_recv_ns_ = recv_ns;
  ++totals_.frames;
  ++window_.frames;
}

StreamWindow StreamStats::TakeWindow(int64_t now_ns) {
  StreamWindow w;
  if (window_.started) {
    const Intervals& in = window_.intervals;
    w.duration_s = static_cast<double>(now_ns - window_.start_ns) * 1e-9;
    w.frames = window_.frames;
    w.datagrams = window_.datagrams;
    w.frame_gaps = window_.gaps;
    w.dropped = totals_.Dropped() - window_.dropped_at_start;
    if (w.duration_s > 0) w.frame_rate_hz = static_cast<double>(w.frames) / w.duration_s;
    if (in.n > 0) {
      w.jitter_rms_ms = std::sqrt(in.m2_ns2 / static_cast<double>(in.n)) * 1e-6;
      w.jitter_max_ms = std::max(in.max_ns - in.mean_ns, in.mean_ns - in.min_ns) * 1e-6;
    }
  }
  window_ = {.started = true, .start_ns = now_ns, .dropped_at_start = totals_.Dropped()};
  return w;
}

std::string StreamStats::Format(const StreamCounters& t, const StreamWindow& w) {
  char buf[768];
  std::snprintf(buf, sizeof buf,
                "window_s=%.2f frame_rate_hz=%.2f jitter_rms_ms=%.3f jitter_max_ms=%.3f window_gaps=%llu "
                "window_dropped=%llu datagrams=%llu frames=%llu objects=%llu frame_gaps=%llu late=%llu "
                "resets=%llu too_short=%llu truncated=%llu bad_size=%llu bad_name=%llu non_finite=%llu "
                "unknown_items=%llu empty=%llu trailing=%llu",
                w.duration_s, w.frame_rate_hz, w.jitter_rms_ms, w.jitter_max_ms,
                static_cast<unsigned long long>(w.frame_gaps), static_cast<unsigned long long>(w.dropped),
                static_cast<unsigned long long>(t.datagrams), static_cast<unsigned long long>(t.frames),
                static_cast<unsigned long long>(t.objects), static_cast<unsigned long long>(t.frame_gaps),
                static_cast<unsigned long long>(t.late_datagrams), static_cast<unsigned long long>(t.frame_resets),
                static_cast<unsigned long long>(t.rejected_too_short),
                static_cast<unsigned long long>(t.rejected_truncated),
                static_cast<unsigned long long>(t.items_bad_size), static_cast<unsigned long long>(t.items_bad_name),
                static_cast<unsigned long long>(t.items_non_finite),
                static_cast<unsigned long long>(t.items_unknown_id),
                static_cast<unsigned long long>(t.empty_datagrams),
                static_cast<unsigned long long>(t.datagrams_with_trailing_bytes));
  return buf;
}

}  // namespace swarm::vicon
