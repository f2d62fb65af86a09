#include "robot_agent/camera/calibrate.h"

#include <gtest/gtest.h>

#include "common/test_util.h"
#include <opencv2/imgcodecs.hpp>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "robot_agent/camera/calibrate_camera_cli.h"
#include "robot_agent/camera/camera_config.h"

namespace swarm::camera {
namespace {

namespace fs = std::filesystem;

const char* Folder(wire::CameraClass c) {
  switch (c) {
    case wire::CameraClass::kRobot: return "robot";
    case wire::CameraClass::kBoundary: return "boundary";
    default: return "neither";
  }
}

class CalibrateTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("swarm_calib_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    for (const char* sub : {"robot", "boundary", "neither"}) fs::create_directories(dir_ / sub);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Training frames in two lights, written as a user would lay them out.
  void WriteTrainingSet() {
    int n = 0;
    for (double light : {1.0, 0.45}) {
      for (const auto& f : StandardSet(light, 2, 500)) {
        const fs::path file = dir_ / Folder(f.truth) / ("frame_" + std::to_string(n++) + ".png");
        ASSERT_TRUE(cv::imwrite(file.string(), f.bgr));
      }
    }
  }
  fs::path dir_;
};

TEST_F(CalibrateTest, LearntThresholdsClassifyHeldOutFrames) {
  WriteTrainingSet();
  const auto frames = LoadLabelledFolder(dir_.string());
  ASSERT_EQ(frames.size(), 48u);
  // Start far from the truth: the calibration must find red and blue itself.
  ClassifierConfig start;
  start.robot = {100, 140, 0.9, 0.9, 0.5};
  start.boundary = {100, 140, 0.9, 0.9, 0.5};
  const CalibrationResult result = Calibrate(frames, start);
  EXPECT_EQ(result.training.correct(), result.training.total()) << result.training.ToString();
  EXPECT_GT(result.robot_separation, 1.0);
  EXPECT_GT(result.boundary_separation, 1.0);
  // Red is learnt around hue 0 and blue around 200-250 deg.
  const HsvRange& red = result.config.robot;
  EXPECT_TRUE(red.hue_min_deg > 300 || red.hue_max_deg < 40) << red.hue_min_deg << ".." << red.hue_max_deg;
  EXPECT_GT(result.config.boundary.hue_min_deg, 150);
  EXPECT_LT(result.config.boundary.hue_max_deg, 290);

  // Held out: other seeds, and a light level between the two trained ones.
  auto held_out = StandardSet(0.7, 2, 9000);
  const auto more = StandardSet(1.0, 2, 9500);
  held_out.insert(held_out.end(), more.begin(), more.end());
  const ConfusionMatrix m = Evaluate(ColorClassifier(result.config), held_out);
  EXPECT_GE(m.accuracy(), 0.95) << m.ToString();
  EXPECT_EQ(m.at(wire::CameraClass::kNeither, wire::CameraClass::kRobot), 0) << m.ToString();
}

// The default floors are for lab light; at a fifth of it every colour falls
// below them. Calibrating with frames taken in that light recovers them.
TEST(Calibrate, DimLightCalibrationRecoversWhatTheDefaultsMiss) {
  const auto train = StandardSet(0.2, 3, 100);
  const auto test = StandardSet(0.2, 3, 7000);
  const ConfusionMatrix before = Evaluate(ColorClassifier(ClassifierConfig{}), test);
  EXPECT_LE(before.accuracy(), 0.3) << before.ToString();
  const CalibrationResult result = Calibrate(train);
  const ConfusionMatrix after = Evaluate(ColorClassifier(result.config), test);
  EXPECT_GE(after.accuracy(), 0.95) << after.ToString();
  EXPECT_LT(result.config.robot.val_min_frac, ClassifierConfig{}.robot.val_min_frac);
}

TEST_F(CalibrateTest, CommandWritesALoadableCameraSection) {
  WriteTrainingSet();
  CalibrateCameraOptions options;
  options.frames_dir = dir_.string();
  options.out_file = (dir_ / "camera.yaml").string();
  options.log_level = "warn";
  ASSERT_EQ(RunCalibrateCamera(options), 0);
  const CameraConfig loaded = LoadCameraConfig(options.out_file);
  EXPECT_NO_THROW(Validate(loaded));
  EXPECT_NE(loaded.classifier, ClassifierConfig{});  // learnt, not the defaults
}

TEST_F(CalibrateTest, BadFoldersGiveClearErrors) {
  EXPECT_TRUE(common::testing::ThrowsWith<std::invalid_argument>(
      [&] { LoadLabelledFolder(dir_.string()); }, "robot: no image files"));  // sub-folders empty
  for (const char* sub : {"robot", "boundary"}) {
    ASSERT_TRUE(cv::imwrite((dir_ / sub / "ok.png").string(), cv::Mat(8, 8, CV_8UC3, cv::Scalar(1, 2, 3))));
  }
  fs::remove_all(dir_ / "neither");
  EXPECT_TRUE(common::testing::ThrowsWith<std::invalid_argument>(
      [&] { LoadLabelledFolder(dir_.string()); }, "neither: missing"));
  fs::create_directories(dir_ / "neither");
  std::ofstream(dir_ / "neither" / "broken.png") << "not a png";
  EXPECT_TRUE(common::testing::ThrowsWith<std::invalid_argument>(
      [&] { LoadLabelledFolder(dir_.string()); }, "broken.png: cannot decode"));
  CalibrateCameraOptions options;
  options.frames_dir = (dir_ / "nope").string();
  options.log_level = "off";
  EXPECT_EQ(RunCalibrateCamera(options), 2);
  EXPECT_THROW(Calibrate({}), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::camera
