#include "ground_station/dashboard/path_decimator.h"

#include <gtest/gtest.h>

namespace swarm::dashboard {
namespace {

constexpr int64_t kMs = 1'000'000;

TEST(PathDecimator, StraightRunAt100HzKeepsOnePointPerCentimetre) {
  PathDecimator d(DecimationOptions{});
  // 10 s at 100 Hz, 10 cm/s: 1000 raw samples over 1 m.
  for (int i = 0; i <= 1000; ++i) d.Offer({{.t_ns = i * 10 * kMs, .x_m = i * 0.001}});
  EXPECT_EQ(d.raw_count(), 1001);
  // First point, then one each 1 cm (allow one for float rounding of the steps).
  EXPECT_GE(d.points().size(), 98u);
  EXPECT_LE(d.points().size(), 102u);
  EXPECT_DOUBLE_EQ(d.head()->x_m, 1.0);
}

TEST(PathDecimator, StandingStillKeepsOnePointPerInterval) {
  PathDecimator d(DecimationOptions{});
  for (int i = 0; i <= 500; ++i) d.Offer({{.t_ns = i * 10 * kMs}});  // 5 s, no motion
  EXPECT_EQ(d.points().size(), 6u);  // t = 0, 1, 2, 3, 4, 5 s
}

TEST(PathDecimator, IgnoresSamplesOlderThanTheLastKept) {
  PathDecimator d(DecimationOptions{});
  d.Offer({{.t_ns = 100 * kMs, .x_m = 0.0}});
  d.Offer({{.t_ns = 200 * kMs, .x_m = 0.5}});
  EXPECT_FALSE(d.Offer({{.t_ns = 150 * kMs, .x_m = 2.0}}));
  EXPECT_EQ(d.points().size(), 2u);
  EXPECT_DOUBLE_EQ(d.head()->x_m, 0.5);
}

TEST(DecimationOptions, ValidateNamesTheField) {
  DecimationOptions o;
  o.min_step_m = 0.0;
  EXPECT_NE(o.Validate().find("min_step_m"), std::string::npos);
  o = {};
  o.max_interval_ns = 0;
  EXPECT_NE(o.Validate().find("max_interval_ns"), std::string::npos);
  EXPECT_EQ(DecimationOptions{}.Validate(), "");
}

}  // namespace
}  // namespace swarm::dashboard
