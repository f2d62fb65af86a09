#include "robot_agent/agent/calibration_file.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

namespace swarm::agent {
namespace {

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string LoadError(const std::string& text) {
  try {
    LoadCalibrationFile(WriteTemp("bad_calibration.yaml", text));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(CalibrationFile, RoundTripsEveryField) {
  CalibrationFile file;
  const CalibrationEntry t{.calibration = {0.8012, 1.0031, 0.0123},
                           .distance_scale_sd = 0.0011, .turn_scale_sd = 0.002, .curvature_rad_per_m_sd = 0.003,
                           .straight_segments = 120, .turn_segments = 131, .dropped_segments = 7,
                           .fitted_from = {"runs/cal/log.db", "runs/odd: name/log.db"}};
  CalibrationEntry e = t;  // the encoder fit adds the wheel geometry
  e.wheel_diameter_left_mm = 41.02;
  e.wheel_diameter_right_mm = 41.13;
  e.wheelbase_mm = 53.21;
  file.robots["epuck1"][wire::OdometryMode::kTime] = t;
  file.robots["epuck1"][wire::OdometryMode::kEncoder] = e;
  file.robots["epuck2"][wire::OdometryMode::kTime] = t;
  const std::string path = WriteTemp("calibration.yaml", CalibrationFileText(file));
  const CalibrationFile back = LoadCalibrationFile(path);
  ASSERT_EQ(back.robots.size(), 2u);
  const CalibrationEntry& bt = back.robots.at("epuck1").at(wire::OdometryMode::kTime);
  EXPECT_EQ(bt.calibration, t.calibration);
  EXPECT_EQ(bt.distance_scale_sd, 0.0011);
  EXPECT_EQ(bt.straight_segments, 120);
  EXPECT_EQ(bt.dropped_segments, 7);
  EXPECT_EQ(bt.fitted_from, t.fitted_from);
  const CalibrationEntry& be = back.robots.at("epuck1").at(wire::OdometryMode::kEncoder);
  EXPECT_EQ(be.wheelbase_mm, 53.21);
  EXPECT_EQ(back.Find("epuck2", wire::OdometryMode::kTime)->distance_scale, 0.8012);
  EXPECT_FALSE(back.Find("epuck2", wire::OdometryMode::kEncoder).has_value());
  EXPECT_FALSE(back.Find("epuck9", wire::OdometryMode::kTime).has_value());
  EXPECT_EQ(back.ToWire().size(), 3u);
}

TEST(CalibrationFile, BadFilesAreRefusedWithFileLineAndKey) {
  const std::string head = "version: 1\nrobots:\n  epuck1:\n    time:\n";
  std::string err = LoadError(head + "      distance_scale: 0.8\n      turn_scale: -1\n      curvature_rad_per_m: 0\n");
  EXPECT_NE(err.find("bad_calibration.yaml:6: robots.epuck1.time.turn_scale = -1: must be in (0, 10)"),
            std::string::npos)
      << err;
  err = LoadError(head + "      distance_scale: 0.8\n      turn_scael: 1\n      curvature_rad_per_m: 0\n");
  EXPECT_NE(err.find(":6: robots.epuck1.time.turn_scael: unknown key"), std::string::npos) << err;
  err = LoadError(head + "      distance_scale: 0.8\n");
  EXPECT_NE(err.find(":5: robots.epuck1.time: needs distance_scale, turn_scale and curvature_rad_per_m"),
            std::string::npos)
      << err;
  err = LoadError("version: 1\nrobots:\n  epuck1:\n    wheels:\n      distance_scale: 1\n");
  EXPECT_NE(err.find(":4: robots.epuck1.wheels: must be time or encoder"), std::string::npos) << err;
  err = LoadError("version: 2\nrobots: {}\n");
  EXPECT_NE(err.find(":1: version = 2: this reader knows version 1"), std::string::npos) << err;
  err = LoadError("robots: {}\n");
  EXPECT_NE(err.find("version: missing"), std::string::npos) << err;
  err = LoadError(head + "      distance_scale: [1\n");
  EXPECT_NE(err.find("bad_calibration.yaml:"), std::string::npos) << err;
  EXPECT_NE(LoadError("").find("robots"), std::string::npos);
  try {
    LoadCalibrationFile("/nonexistent/robots.yaml");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/robots.yaml: cannot read calibration file");
  }
}

}  // namespace
}  // namespace swarm::agent
