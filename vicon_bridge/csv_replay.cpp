#include "vicon_bridge/csv_replay.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include "common/clock.h"
#include "common/strings.h"

namespace swarm::vicon {

void ReplayOptions::Validate() const {
  if (!as_fast_as_possible && (!(speed > 0.0) || !std::isfinite(speed) || speed > 1e6)) {
    throw std::invalid_argument("--speed: must be a positive number or 'max', got " + std::to_string(speed));
  }
}

ReplayOptions ParseReplaySpeed(const std::string& text) {
  ReplayOptions options;
  if (text == "max") {
    options.as_fast_as_possible = true;
    return options;
  }
  const std::optional<double> speed = common::ParseWholeDouble(text);
  if (!speed) throw std::invalid_argument("--speed: expected a positive number or 'max', got '" + text + "'");
  options.speed = *speed;
  options.Validate();
  return options;
}

ReplayClock SteadyReplayClock() {
  ReplayClock clock;
  // MonotonicNowNs is CLOCK_MONOTONIC, the clock of steady_clock's epoch below.
  clock.now_ns = common::MonotonicNowNs;
  clock.sleep_until = [](int64_t until_ns) {
    std::this_thread::sleep_until(std::chrono::steady_clock::time_point(std::chrono::nanoseconds(until_ns)));
  };
  return clock;
}

ReplayResult ReplayCsv(const CsvRecording& recording, const ReplayOptions& options, const ReplayClock& clock,
                       const std::function<void(const CsvFrame&)>& on_frame, const StopPredicate& stop_requested) {
  auto stop = [&] { return stop_requested && stop_requested(); };
  options.Validate();
  constexpr int64_t kSliceNs = 100'000'000;
  ReplayResult result;
  if (recording.frames.empty()) return result;
  const uint64_t frame0 = recording.frames.front().frame_number;
  const long double ns_per_frame = 1e9L / static_cast<long double>(recording.frame_rate_hz) /
                                   static_cast<long double>(options.speed);
  const int64_t start_ns = clock.now_ns();
  for (const CsvFrame& frame : recording.frames) {
    if (stop()) {
      result.stopped = true;
      break;
    }
    if (!options.as_fast_as_possible) {
      const int64_t due_ns =
          start_ns + static_cast<int64_t>(std::llround(static_cast<long double>(frame.frame_number - frame0) * ns_per_frame));
      for (int64_t now = clock.now_ns(); now < due_ns; now = clock.now_ns()) {
        if (stop()) break;
        clock.sleep_until(std::min(due_ns, now + kSliceNs));
      }
      if (stop()) {
        result.stopped = true;
        break;
      }
      result.max_lateness_ns = std::max(result.max_lateness_ns, clock.now_ns() - due_ns);
    }
    on_frame(frame);
    ++result.frames_played;
  }
  return result;
}

}  // namespace swarm::vicon
