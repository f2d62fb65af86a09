#include "sim_agents/camera_model.h"

#include <cmath>

#include <gtest/gtest.h>

namespace swarm::sim {
namespace {

TEST(CameraModel, FitsThesisTable42) {
  const CameraSpec spec;
  // Pooled Table 4-2 rates, at the normal detection range (beyond close range).
  EXPECT_NEAR(MisrecognitionProbability(spec, 310, 0.03), 27.0 / 92.0, 0.002);
  EXPECT_NEAR(MisrecognitionProbability(spec, 147, 0.03), 55.0 / 119.0, 0.002);
  // Darker is worse; brighter is better.
  EXPECT_GT(MisrecognitionProbability(spec, 50, 0.03), MisrecognitionProbability(spec, 147, 0.03));
  EXPECT_LT(MisrecognitionProbability(spec, 1000, 0.03), MisrecognitionProbability(spec, 310, 0.03));
}

TEST(CameraModel, CloseRangeIsWorse) {
  const CameraSpec spec;
  const double far = MisrecognitionProbability(spec, 310, 0.05);
  EXPECT_DOUBLE_EQ(MisrecognitionProbability(spec, 310, spec.close_range_m), far);
  EXPECT_GT(MisrecognitionProbability(spec, 310, 0.5 * spec.close_range_m), far);
  EXPECT_DOUBLE_EQ(MisrecognitionProbability(spec, 310, 0.0), 1.0);
}

TEST(CameraModel, AnswerFrequencies) {
  const CameraSpec spec;
  Rng rng(3);
  const int n = 20000;
  int wrong_boundary = 0, wrong_robot = 0;
  for (int k = 0; k < n; ++k) {
    const auto b = CameraAnswer(spec, wire::CameraClass::kBoundary, 0.03, rng);
    EXPECT_NE(b, wire::CameraClass::kRobot);  // a missed boundary reads "neither"
    wrong_boundary += b != wire::CameraClass::kBoundary;
    wrong_robot += CameraAnswer(spec, wire::CameraClass::kRobot, 0.03, rng) != wire::CameraClass::kRobot;
    EXPECT_EQ(CameraAnswer(spec, wire::CameraClass::kNeither, 0.03, rng), wire::CameraClass::kNeither);
  }
  const double p = MisrecognitionProbability(spec, 310, 0.03);
  const double tol = 4 * std::sqrt(p * (1 - p) / n);
  EXPECT_NEAR(wrong_boundary / double(n), p, tol);
  EXPECT_NEAR(wrong_robot / double(n), p, tol);
}

}  // namespace
}  // namespace swarm::sim
