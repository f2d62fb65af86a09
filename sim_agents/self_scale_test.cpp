#include "sim_agents/self_scale.h"

#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

namespace swarm::sim {
namespace {

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Thesis Table 4-3: robots with time-based dead reckoning believe the 0.75 m
// x 1 m arena to be 126-168 % x 143-166 % of its size after 8 minutes. With
// the default error model that error must emerge (nothing in the model
// names a target scale): median over 3 seeds x 2 robots.
TEST(SelfScale, DefaultErrorModelGivesThesisLikeSelfScale) {
  std::vector<double> scale, ex, ey;
  for (uint64_t seed : {1000u, 1001u, 1002u}) {
    for (const SelfScale& s : MeasureSelfScale(Table43Spec(2, seed))) {
      ASSERT_TRUE(s.ok);
      scale.push_back(s.scale);
      ex.push_back(s.extent_ratio_x);
      ey.push_back(s.extent_ratio_y);
    }
  }
  // Believed distances longer than true (s > 1), by about 1 / distance_scale.
  EXPECT_GT(Median(scale), 1.05);
  EXPECT_LT(Median(scale), 1.45);
  // Extents of the order of the thesis's (1.26-1.68, 1.43-1.66).
  EXPECT_GT(Median(ex), 1.2);
  EXPECT_LT(Median(ex), 2.3);
  EXPECT_GT(Median(ey), 1.2);
  EXPECT_LT(Median(ey), 2.0);
}

// Encoder odometry (the thesis's future work) sees the speed calibration:
// its scale error is much smaller.
TEST(SelfScale, EncoderOdometryRemovesMostOfTheScaleError) {
  std::vector<double> scale, ex;
  for (uint64_t seed : {1000u, 1001u, 1002u}) {
    SimSpec spec = Table43Spec(2, seed);
    spec.controller.odometry = wire::OdometryMode::kEncoder;
    for (const SelfScale& s : MeasureSelfScale(spec)) {
      ASSERT_TRUE(s.ok);
      scale.push_back(s.scale);
      ex.push_back(s.extent_ratio_x);
    }
  }
  EXPECT_GT(Median(scale), 0.85);
  EXPECT_LT(Median(scale), 1.1);
  EXPECT_LT(Median(ex), 1.5);
}

}  // namespace
}  // namespace swarm::sim
