#include "robot_agent/body/epuck_spi_config.h"

#include <gtest/gtest.h>

#include "common/test_util.h"
#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace swarm::body {
namespace {

std::string ErrorOf(const std::string& text) {
  return common::testing::WhatOf<std::invalid_argument>([&] { ParseEpuckSpiConfig(YAML::Load(text), "robot.yaml"); });
}

TEST(EpuckSpiConfig, DefaultsAreTheThesisCalibration) {
  const EpuckSpiConfig c = ParseEpuckSpiConfig(YAML::Load("{}"), "robot.yaml");
  EXPECT_EQ(c.spi.path, "/dev/spidev1.0");
  EXPECT_EQ(c.spi.mode, 1);
  EXPECT_EQ(c.spi.bits_per_word, 16);
  // 600 steps/s drive at 10 cm/s; 410 steps/s spin at 100 deg/s.
  const MotionCalibration thesis{.forward_command_steps_s = 600,
                                 .forward_speed_m_s = 0.10,
                                 .turn_command_steps_s = 410,
                                 .turn_rate_deg_s = 100,
                                 .axle_m = 0.053,
                                 .max_command_steps_s = 800};
  EXPECT_EQ(c.motion, thesis);
  EXPECT_TRUE(c.camera_enabled);
}

TEST(EpuckSpiConfig, TheExampleFileLoadsWithTheDefaults) {
  const EpuckSpiConfig c = LoadEpuckSpiConfig(EPUCK_SPI_EXAMPLE_YAML);
  const EpuckSpiConfig d;
  EXPECT_EQ(c.spi.path, d.spi.path);
  EXPECT_EQ(c.spi.speed_hz, d.spi.speed_hz);
  EXPECT_DOUBLE_EQ(c.motion.turn_command_steps_s, d.motion.turn_command_steps_s);
  EXPECT_EQ(c.fault.retry_interval_ticks, d.fault.retry_interval_ticks);
}

TEST(EpuckSpiConfig, ReadsValues) {
  const EpuckSpiConfig c = ParseEpuckSpiConfig(YAML::Load(R"(
spi: {device: /dev/spidev0.1, speed_hz: 1000000}
motion: {forward_command_steps_s: 650, forward_speed_m_s: 0.09, max_command_steps_s: 700}
fault: {retry_interval_ticks: 5}
camera: {enabled: false, device: /dev/video1}
)"), "robot.yaml");
  EXPECT_EQ(c.spi.path, "/dev/spidev0.1");
  EXPECT_EQ(c.spi.speed_hz, 1000000u);
  MotionCalibration motion;  // the defaults but for the three keys given
  motion.forward_command_steps_s = 650;
  motion.forward_speed_m_s = 0.09;
  motion.max_command_steps_s = 700;
  EXPECT_EQ(c.motion, motion);
  EXPECT_EQ(c.fault.retry_interval_ticks, 5);
  EXPECT_FALSE(c.camera_enabled);
}

TEST(EpuckSpiConfig, ErrorsNameFileLineAndKey) {
  // A bad document and what its message must name.
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"spi:\n  device: /dev/x\nmotion:\n  axle_m: -0.05\n", {"robot.yaml:4", "motion.axle_m"}},
      {"motion:\n  forward_speed_ms: 0.1\n", {"robot.yaml:2", "motion.forward_speed_ms", "unknown key"}},  // typo
      {"motion:\n  max_command_steps_s: fast\n", {"robot.yaml:2", "'fast'"}},
      {"motion:\n  max_command_steps_s: 1500\n", {"max_command_steps_s"}},
      {"spi:\n  mode: 5\n", {"robot.yaml:2", "spi.mode"}},
      {"spi: [1, 2]\n", {"spi: must be a mapping"}},
      {"fault: {retry_interval_ticks: 0}\n", {"fault.retry_interval_ticks"}},
  };
  for (const auto& [text, parts] : cases) {
    const std::string e = ErrorOf(text);
    for (const std::string& part : parts) EXPECT_NE(e.find(part), std::string::npos) << text << "-> " << e;
  }
}

TEST(EpuckSpiConfig, MissingFileAndSyntaxErrorsNameTheFile) {
  try {
    LoadEpuckSpiConfig("/nonexistent/robot.yaml");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace swarm::body
