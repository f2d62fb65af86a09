#include "common/logging.h"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace swarm::common {
namespace {

// spdlog::level::from_str maps unknown names to "off", which would silently
// hide every message after a typo: parse strictly instead.
bool ParseLevel(std::string_view name, spdlog::level::level_enum& level) {
  static constexpr struct {
    std::string_view name;
    spdlog::level::level_enum level;
  } kLevels[] = {
      {"trace", spdlog::level::trace}, {"debug", spdlog::level::debug},
      {"info", spdlog::level::info},   {"warn", spdlog::level::warn},
      {"error", spdlog::level::err},   {"critical", spdlog::level::critical},
      {"off", spdlog::level::off},
  };
  for (const auto& l : kLevels) {
    if (l.name == name) {
      level = l.level;
      return true;
    }
  }
  return false;
}

}  // namespace

bool IsValidLogLevel(std::string_view level) {
  spdlog::level::level_enum unused;
  return ParseLevel(level, unused);
}

void SetupLogging(std::string_view component, std::string_view level) {
  spdlog::level::level_enum parsed;
  if (!ParseLevel(level, parsed)) {
    throw std::invalid_argument("--log-level: unknown level '" + std::string(level) + "' (expected one of " +
                                std::string(kLogLevels) + ")");
  }
  // stderr keeps stdout free for machine-readable output (benchmarks, tools).
  auto logger = std::make_shared<spdlog::logger>(std::string(component),
                                                 std::make_shared<spdlog::sinks::stderr_color_sink_mt>());
  logger->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%n] [%^%l%$] %v");
  logger->set_level(parsed);
  logger->flush_on(spdlog::level::warn);
  spdlog::set_default_logger(logger);
}

}  // namespace swarm::common
