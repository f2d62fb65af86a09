#include "robot_agent/camera/camera_config.h"

#include <gtest/gtest.h>

#include "common/test_util.h"
#include <yaml-cpp/yaml.h>

#include <stdexcept>

namespace swarm::camera {
namespace {

std::string ErrorOf(const std::string& text) {
  return common::testing::WhatOf<std::invalid_argument>([&] { ParseCameraConfig(YAML::Load(text), "robot.yaml"); });
}

TEST(CameraConfig, MissingSectionGivesDefaults) {
  EXPECT_EQ(ParseCameraConfig(YAML::Load("spi: {}"), "robot.yaml"), CameraConfig{});
}

TEST(CameraConfig, ReadsThresholds) {
  const CameraConfig c = ParseCameraConfig(YAML::Load(R"(
camera:
  device: /dev/video2
  flush_frames: 2
  robot: {hue_min_deg: 350, hue_max_deg: 15, sat_min_frac: 0.5, val_min_frac: 0.3, min_area_frac: 0.05}
)"), "robot.yaml");
  EXPECT_EQ(c.capture.device, "/dev/video2");
  EXPECT_EQ(c.capture.flush_frames, 2);
  EXPECT_DOUBLE_EQ(c.classifier.robot.hue_min_deg, 350);
  EXPECT_DOUBLE_EQ(c.classifier.robot.min_area_frac, 0.05);
  EXPECT_EQ(c.classifier.boundary, ClassifierConfig{}.boundary);
}

TEST(CameraConfig, YamlRoundTrip) {
  CameraConfig c;
  c.capture.device = "/dev/video1";
  c.classifier.robot.hue_min_deg = 344;
  c.classifier.boundary.min_area_frac = 0.125;
  EXPECT_EQ(ParseCameraConfig(YAML::Load(CameraConfigYaml(c)), "out.yaml"), c);
}

TEST(CameraConfig, ErrorsNameFileLineAndKey) {
  std::string e = ErrorOf("camera:\n  robot:\n    sat_min_frac: 2\n");
  EXPECT_EQ(common::testing::MissingParts(e, {"robot.yaml:3", "camera.robot.sat_min_frac"}), "") << e;
  e = ErrorOf("camera:\n  robot:\n    hue_centre_deg: 0\n");
  EXPECT_EQ(common::testing::MissingParts(e, {"robot.yaml:3", "unknown key"}), "") << e;
  e = ErrorOf("camera:\n  width_px: wide\n");
  EXPECT_NE(e.find("camera.width_px"), std::string::npos) << e;
  e = ErrorOf("camera:\n  flush_frames: 99\n");
  EXPECT_NE(e.find("robot.yaml:2"), std::string::npos) << e;
}

}  // namespace
}  // namespace swarm::camera
