// Clock helpers, in integer nanoseconds (the wire's time unit).
//
// Monotonic: for durations, rates and deadlines inside one process (never
// jumps; not comparable across hosts). Realtime: wall clock, ns since the
// Unix epoch, for timestamps another process or host reads (e.g. recv_ns).
#pragma once

#include <time.h>

#include <cmath>
#include <cstdint>
#include <ctime>
#include <string>

namespace swarm::common {

inline int64_t ToNs(const timespec& ts) { return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec; }

// CLOCK_MONOTONIC now, ns since an arbitrary start (boot).
inline int64_t MonotonicNowNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ToNs(ts);
}

// CLOCK_REALTIME now, ns since 1970-01-01 UTC.
inline int64_t RealtimeNowNs() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return ToNs(ts);
}

// The UTC wall time now as "YYYYmmdd-HHMMSS" (trial ids, run folder names).
inline std::string UtcStamp() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", &tm);
  return buf;
}

inline double NsToS(int64_t ns) { return static_cast<double>(ns) * 1e-9; }
inline int64_t SToNs(double s) { return static_cast<int64_t>(std::llround(s * 1e9)); }

}  // namespace swarm::common
