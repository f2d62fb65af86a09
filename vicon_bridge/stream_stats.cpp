#include "vicon_bridge/stream_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace swarm::vicon {

void StreamStats::OnDatagram(const ParsedDatagram& d, size_t bytes, int64_t recv_ns) {
  if (!window_started_) {
    window_started_ = true;
    window_start_ns_ = recv_ns;
    window_dropped_start_ = totals_.Dropped();
  }
  ++totals_.datagrams;
  ++window_datagrams_;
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
    window_gaps_ += skipped;
    const double interval_ns =
        static_cast<double>(recv_ns - newest_frame_recv_ns_) / static_cast<double>(frame - newest_frame_);
    ++n_intervals_;
    const double delta = interval_ns - mean_interval_ns_;
    mean_interval_ns_ += delta / static_cast<double>(n_intervals_);
    m2_interval_ += delta * (interval_ns - mean_interval_ns_);
    min_interval_ns_ = n_intervals_ == 1 ? interval_ns : std::min(min_interval_ns_, interval_ns);
    max_interval_ns_ = n_intervals_ == 1 ? interval_ns : std::max(max_interval_ns_, interval_ns);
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
  ++window_frames_;
}

StreamWindow StreamStats::TakeWindow(int64_t now_ns) {
  StreamWindow w;
  if (window_started_) {
    w.duration_s = static_cast<double>(now_ns - window_start_ns_) * 1e-9;
    w.frames = window_frames_;
    w.datagrams = window_datagrams_;
    w.frame_gaps = window_gaps_;
    w.dropped = totals_.Dropped() - window_dropped_start_;
    if (w.duration_s > 0) w.frame_rate_hz = static_cast<double>(w.frames) / w.duration_s;
    if (n_intervals_ > 0) {
      w.jitter_rms_ms = std::sqrt(m2_interval_ / static_cast<double>(n_intervals_)) * 1e-6;
      w.jitter_max_ms =
          std::max(max_interval_ns_ - mean_interval_ns_, mean_interval_ns_ - min_interval_ns_) * 1e-6;
    }
  }
  window_started_ = true;
  window_start_ns_ = now_ns;
  window_frames_ = window_datagrams_ = window_gaps_ = 0;
  window_dropped_start_ = totals_.Dropped();
  n_intervals_ = 0;
  mean_interval_ns_ = m2_interval_ = min_interval_ns_ = max_interval_ns_ = 0.0;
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
