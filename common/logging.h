// Logging set-up shared by every executable: spdlog's default logger on
// stderr with a timestamp, the component name and the level:
//
//   [2026-12-13 11:52:07.123] [robot_agent] [info] joined domain 0
//
// After SetupLogging, code logs with spdlog::info(...) etc. This header does
// not include spdlog so it stays cheap to include.
#pragma once

#include <string_view>

namespace swarm::common {

// The accepted --log-level values, for help texts.
inline constexpr std::string_view kLogLevels = "trace, debug, info, warn, error, critical, off";

// Replaces spdlog's default logger with one named `component` at `level`
// (one of kLogLevels). Throws std::invalid_argument naming the bad level and
// listing the valid ones; the previous logger is left in place then.
void SetupLogging(std::string_view component, std::string_view level);

// True if `level` is one of kLogLevels.
bool IsValidLogLevel(std::string_view level);

}  // namespace swarm::common
