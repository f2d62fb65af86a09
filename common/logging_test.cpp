#include "common/logging.h"

#include <spdlog/spdlog.h>

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace swarm::common {
namespace {

TEST(Logging, SetsComponentAndLevel) {
  SetupLogging("robot_agent", "debug");
  EXPECT_EQ(spdlog::default_logger()->name(), "robot_agent");
  EXPECT_EQ(spdlog::get_level(), spdlog::level::debug);
  SetupLogging("ground_station", "warn");
  EXPECT_EQ(spdlog::default_logger()->name(), "ground_station");
  EXPECT_EQ(spdlog::get_level(), spdlog::level::warn);
}

TEST(Logging, BadLevelNamesItAndKeepsLogger) {
  SetupLogging("keep_me", "info");
  try {
    SetupLogging("other", "verbose");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--log-level"), std::string::npos) << what;
    EXPECT_NE(what.find("'verbose'"), std::string::npos) << what;
    EXPECT_NE(what.find("debug"), std::string::npos) << what;  // lists valid levels
  }
  EXPECT_EQ(spdlog::default_logger()->name(), "keep_me");
}

TEST(Logging, ValidLevels) {
  for (const char* level : {"trace", "debug", "info", "warn", "error", "critical", "off"}) {
    EXPECT_TRUE(IsValidLogLevel(level)) << level;
  }
  EXPECT_FALSE(IsValidLogLevel("warning"));
  EXPECT_FALSE(IsValidLogLevel("INFO"));
  EXPECT_FALSE(IsValidLogLevel(""));
}

}  // namespace
}  // namespace swarm::common
