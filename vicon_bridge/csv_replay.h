// Plays a CsvRecording back at its original timing, at a speed factor, or
// as fast as possible.
//
// Frame k is due at start + (frame_k - frame_0) / frame_rate_hz / speed on
// the replay clock; the schedule is absolute, so sleep overshoot does not
// accumulate. The clock is injected so tests run on a fake clock.
#pragma once

#include <cstdint>
#include <functional>

#include "vicon_bridge/csv_recording.h"

namespace swarm::vicon {

struct ReplayOptions {
  double speed = 1.0;                 // 2.0 = twice as fast as recorded
  bool as_fast_as_possible = false;   // ignore timing ("--speed max")
  void Validate() const;              // throws std::invalid_argument naming the field
};

// Parses "--speed" values: a positive number or "max".
ReplayOptions ParseReplaySpeed(const std::string& text);

struct ReplayClock {
  std::function<int64_t()> now_ns;                    // monotonic
  std::function<void(int64_t until_ns)> sleep_until;  // may return early; the replayer re-checks
};

// std::chrono::steady_clock and std::this_thread::sleep_until.
ReplayClock SteadyReplayClock();

struct ReplayResult {
  uint64_t frames_played = 0;
  int64_t max_lateness_ns = 0;   // worst (actual - due) at delivery
  bool stopped = false;          // `stop` was set before the end
};

// Returns true once the caller wants to stop (e.g. common::StopRequested).
using StopPredicate = std::function<bool()>;

// Calls `on_frame` for each frame at its due time. Stops early when
// `stop_requested` (if given) returns true; sleeps are cut into <= 100 ms
// slices to notice it.
ReplayResult ReplayCsv(const CsvRecording& recording, const ReplayOptions& options, const ReplayClock& clock,
                       const std::function<void(const CsvFrame&)>& on_frame,
                       const StopPredicate& stop_requested = {});

}  // namespace swarm::vicon
