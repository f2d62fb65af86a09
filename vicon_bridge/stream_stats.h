// Health of the incoming mocap stream: rate, receive jitter, drops.
//
// Fed once per datagram with its frame number and host receive time
// (CLOCK_REALTIME ns, from the kernel's SO_TIMESTAMPNS when available).
// Frame-level figures use the first datagram of each frame:
//   frame_rate_hz  frames per second of receive time over the window
//   jitter_rms_ms  RMS deviation of the receive interval per frame from its
//                  mean over the window (a perfect stream has 0)
//   jitter_max_ms  largest such deviation
//   frame_gaps     frame numbers skipped (never received), summed
// The window restarts after each TakeWindow(); totals never reset.
#pragma once

#include <cstdint>
#include <string>

#include "vicon_bridge/tracker_packet.h"

namespace swarm::vicon {

// Totals since the bridge started. Whole datagrams rejected
// (DatagramError) and items dropped (ItemDrops) are counted by their reason.
struct StreamCounters {
  uint64_t datagrams = 0;              // received, valid or not
  uint64_t bytes = 0;                  // their payload bytes
  uint64_t rejected_too_short = 0;     // DatagramError::kTooShort
  uint64_t rejected_truncated = 0;     // DatagramError::kTruncated
  uint64_t datagrams_with_trailing_bytes = 0;  // bytes after the last item (ignored, objects kept)
  uint64_t empty_datagrams = 0;        // zero items declared
  uint64_t items_unknown_id = 0;       // skipped by size (not an error)
  uint64_t items_bad_size = 0;         // ItemDrops::bad_object_size
  uint64_t items_bad_name = 0;         // ItemDrops::bad_name
  uint64_t items_non_finite = 0;       // ItemDrops::non_finite
  uint64_t objects = 0;                // valid objects parsed
  uint64_t frames = 0;                 // distinct increasing frame numbers
  uint64_t frame_gaps = 0;             // frame numbers never seen
  uint64_t late_datagrams = 0;         // frame number older than the newest
  uint64_t frame_resets = 0;           // frame number jumped back far (Tracker restarted)
  uint64_t Dropped() const {
    return rejected_too_short + rejected_truncated + items_bad_size + items_bad_name + items_non_finite;
  }
};

// One window (TakeWindow); the figures are defined at the top of this file.
struct StreamWindow {
  double duration_s = 0.0;     // receive time the window spans
  uint64_t frames = 0;         // distinct new frames
  uint64_t datagrams = 0;      // datagrams received
  uint64_t frame_gaps = 0;     // frame numbers skipped
  uint64_t dropped = 0;        // StreamCounters::Dropped() within the window
  double frame_rate_hz = 0.0;  // frames / duration_s
  double jitter_rms_ms = 0.0;
  double jitter_max_ms = 0.0;
};

class StreamStats {
 public:
  void OnDatagram(const ParsedDatagram& datagram, size_t bytes, int64_t recv_ns);
  // The window since the last call (or the first datagram), then starts a new one.
  StreamWindow TakeWindow(int64_t now_ns);

  const StreamCounters& totals() const { return totals_; }
  // "key=value ..." for logs and the exit summary.
  static std::string Format(const StreamCounters& totals, const StreamWindow& window);

 private:
  StreamCounters totals_;
  bool have_frame_ = false;
  uint64_t newest_frame_ = 0;
  int64_t newest_frame_recv_ns_ = 0;

  // Per-frame receive intervals (ns) for the jitter: mean and M2 by
  // Welford's update, min and max.
  struct Intervals {
    uint64_t n = 0;
    double mean_ns = 0.0, m2_ns2 = 0.0, min_ns = 0.0, max_ns = 0.0;
    void Add(double interval_ns);
  };
  // What the current window has counted since it started.
  struct Window {
    bool started = false;
    int64_t start_ns = 0;
    uint64_t frames = 0, datagrams = 0, gaps = 0;
    uint64_t dropped_at_start = 0;  // totals_.Dropped() when it started
    Intervals intervals;
  };
  Window window_;
};

}  // namespace swarm::vicon
