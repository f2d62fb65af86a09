// SilenceWatch: which running robots have been silent too long, for the
// trial's "no telemetry for 2 s" loss rule.
//
// Times are CLOCK_MONOTONIC ns (common::MonotonicNowNs), never the wall clock:
// a wall clock stepped forward (NTP, a lab machine's clock set by hand) would
// make every robot look silent at once. And it is fair to the robots when the
// ground station itself did not run: if two rounds of the watch are more than
// `paused_ns` apart (the process stopped, the machine stalled or suspended),
// telemetry sent meanwhile may still be queued for delivery, so every robot's
// silence is timed again from that round on.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>

namespace swarm::orchestrator {

class SilenceWatch {
 public:
  SilenceWatch(int64_t silent_ns, int64_t paused_ns) : silent_ns_(silent_ns), paused_ns_(paused_ns) {}

  // Starts a round at `now_ns`; returns how long the watch did not run if
  // that is longer than `paused_ns` (silence is then timed from now), else 0.
  int64_t BeginRound(int64_t now_ns) {
    const int64_t gap_ns = last_round_ns_ < 0 ? 0 : now_ns - last_round_ns_;
    last_round_ns_ = now_ns;
    if (gap_ns <= paused_ns_) return 0;
    timed_from_ns_ = now_ns;
    return gap_ns;
  }

  // How long a robot last heard at `last_heard_ns` counts as silent at `now_ns`.
  int64_t SilenceNs(int64_t last_heard_ns, int64_t now_ns) const {
    return now_ns - std::max(last_heard_ns, timed_from_ns_);
  }
  bool Silent(int64_t last_heard_ns, int64_t now_ns) const { return SilenceNs(last_heard_ns, now_ns) > silent_ns_; }

 private:
  int64_t silent_ns_;
  int64_t paused_ns_;
  int64_t last_round_ns_ = -1;
  int64_t timed_from_ns_ = std::numeric_limits<int64_t>::min();
};

}  // namespace swarm::orchestrator
