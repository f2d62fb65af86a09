#include "robot_agent/camera/color_classifier.h"

#include <gtest/gtest.h>

#include "common/test_util.h"
#include <opencv2/imgproc.hpp>

#include <stdexcept>

#include "robot_agent/camera/confusion_matrix.h"
#include "robot_agent/camera/synthetic_frames.h"

namespace swarm::camera {
namespace {

using wire::CameraClass;

ConfusionMatrix RunSet(double light, int repeats, uint64_t seed) {
  const ColorClassifier classifier(ClassifierConfig{});
  return Evaluate(classifier, StandardSet(light, repeats, seed));
}

// Lab light (the thesis's 310 lux): red discs from 5 to 45 cm, the blue wall
// from 5 to 40 cm and three kinds of neither are all classified correctly.
TEST(ColorClassifier, ConfusionMatrixInLabLightIsDiagonal) {
  const ConfusionMatrix m = RunSet(1.0, 3, 11);
  EXPECT_EQ(m.at(CameraClass::kRobot, CameraClass::kRobot), 15) << m.ToString();
  EXPECT_EQ(m.at(CameraClass::kBoundary, CameraClass::kBoundary), 12) << m.ToString();
  EXPECT_EQ(m.at(CameraClass::kNeither, CameraClass::kNeither), 9) << m.ToString();
  EXPECT_EQ(m.correct(), m.total()) << m.ToString();
}

// Dim light (about half) with stronger sensor noise: still all correct.
TEST(ColorClassifier, ConfusionMatrixInDimNoisyLightIsDiagonal) {
  const ConfusionMatrix m = RunSet(0.45, 3, 23);
  EXPECT_EQ(m.correct(), m.total()) << m.ToString();
}

// Dark (light 0.12, noise sigma 25): the colours sink below the value floor.
// The classifier must then say "neither" rather than guess: no frame of any
// kind is given the other colour's class, and no neither-frame becomes a
// robot or a boundary. (The controller maps "neither" to robot, which is
// exactly the thesis's low-lux boundary misrecognition, Table 4-2.)
TEST(ColorClassifier, ConfusionMatrixInTheDarkFallsBackToNeither) {
  const ConfusionMatrix m = RunSet(0.12, 3, 37);
  EXPECT_EQ(m.at(CameraClass::kRobot, CameraClass::kBoundary), 0) << m.ToString();
  EXPECT_EQ(m.at(CameraClass::kBoundary, CameraClass::kRobot), 0) << m.ToString();
  EXPECT_EQ(m.at(CameraClass::kNeither, CameraClass::kRobot), 0) << m.ToString();
  EXPECT_EQ(m.at(CameraClass::kNeither, CameraClass::kBoundary), 0) << m.ToString();
  // And the dark really hurts: most boundary frames are missed.
  EXPECT_GE(m.at(CameraClass::kBoundary, CameraClass::kNeither), 6) << m.ToString();
}

TEST(ColorClassifier, RedWinsOverTheWallBehindARobot) {
  SceneSpec wall;
  wall.kind = SceneKind::kBoundary;
  wall.distance_m = 0.3;
  cv::Mat img = RenderScene(wall);
  cv::circle(img, {320, 240}, 90, cv::Scalar(30, 30, 200), cv::FILLED);  // a robot in front of it
  const Classification c = ColorClassifier({}).Classify(img);
  EXPECT_EQ(c.camera_class, CameraClass::kRobot);
  EXPECT_GT(c.boundary_frac, 0.08);  // the wall is seen too
}

TEST(ColorClassifier, AreaFractionsGrowAsTheRobotComesCloser) {
  const ColorClassifier classifier({});
  double previous = 0;
  for (double d : {0.45, 0.3, 0.2, 0.1}) {
    SceneSpec s;
    s.kind = SceneKind::kRobot;
    s.distance_m = d;
    const double frac = classifier.Classify(RenderScene(s)).robot_frac;
    EXPECT_GT(frac, previous) << "d = " << d;
    previous = frac;
  }
}

TEST(ColorClassifier, HueRangeWrapsThroughZero) {
  // Pure red sits at hue 0: only a wrapping range (340 -> 20) catches both
  // sides of it.
  cv::Mat img(100, 100, CV_8UC3, cv::Scalar(0, 10, 220));   // hue just above 0
  img(cv::Rect(0, 0, 50, 100)).setTo(cv::Scalar(10, 0, 220));  // hue just below 360
  ClassifierConfig config;
  const ColorClassifier wrap(config);
  EXPECT_NEAR(wrap.Classify(img).robot_frac, 1.0, 1e-9);
  config.robot.hue_min_deg = 0;
  config.robot.hue_max_deg = 20;
  EXPECT_NEAR(ColorClassifier(config).Classify(img).robot_frac, 0.5, 0.03);
}

TEST(ColorClassifier, RejectsBadFramesAndConfigs) {
  const ColorClassifier classifier({});
  EXPECT_THROW(classifier.Classify(cv::Mat()), std::invalid_argument);
  EXPECT_THROW(classifier.Classify(cv::Mat(10, 10, CV_8UC1)), std::invalid_argument);
  ClassifierConfig bad;
  bad.robot.sat_min_frac = 1.5;
  EXPECT_TRUE(common::testing::ThrowsWith<std::invalid_argument>(
      [&] { ColorClassifier c(bad); }, "camera.robot.sat_min_frac"));
  bad = {};
  bad.boundary.hue_max_deg = 400;
  EXPECT_THROW(ColorClassifier{bad}, std::invalid_argument);
  bad = {};
  bad.process_width_px = 2;
  EXPECT_THROW(ColorClassifier{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace swarm::camera
