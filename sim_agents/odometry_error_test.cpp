#include "sim_agents/odometry_error.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "sim_agents/test_util.h"
#include "sim_agents/world.h"

namespace swarm::sim {
namespace {

TEST(OdometryError, DrawsFollowTheSpec) {
  OdometryErrorSpec spec;
  Rng rng(11);
  const int n = 20000;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < n; ++k) {
    const double v = DrawDriveErrors(spec, rng).distance_scale;
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, spec.distance_scale.mean, 4 * spec.distance_scale.sd / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), spec.distance_scale.sd, 0.03 * spec.distance_scale.sd);
}

TEST(OdometryError, DriveTickWithoutErrorsIsExact) {
  const OdometryErrorSpec spec = testing::PerfectSpec().odometry_error;
  Rng rng(1);
  DriveErrors e = DrawDriveErrors(spec, rng);
  const WheelTravel w = DriveTick(e, spec, 0.1, 0.05, 0.0, 0.01, rng);
  EXPECT_DOUBLE_EQ(w.ground_left_m, 0.001);
  EXPECT_DOUBLE_EQ(w.ground_right_m, 0.0005);
  EXPECT_DOUBLE_EQ(w.steps_left_m, 0.001);
}

// Straight runs in open space: the ratio of true to commanded distance that
// each robot ends up with is the one its drawn parameters predict
// (distance scale x mean battery factor x loop period ratio), while the
// wheel noise and loop jitter only add zero-mean scatter.
TEST(OdometryError, ScaleRatioMatchesDrawnParameters) {
  SimSpec spec;
  // Wide open space: no robot may meet a wall or another robot. Each robot
  // travels about 30 m (whatever its curvature), so starts 35 m from the
  // walls and 63 m apart guarantee it.
  spec.arena.width_m = 260.0;
  spec.arena.height_m = 260.0;
  const int n = 16;
  for (int i = 0; i < n; ++i) {
    spec.robots.push_back(testing::Robot(testing::Id(i), 35.0 + 63.0 * (i % 4), 35.0 + 63.0 * (i / 4), 0.0));
  }
  World world(spec);
  std::vector<controller::WheelCommand> cmd(n);
  for (auto& c : cmd) c.left_m_s = c.right_m_s = 0.1;
  const int ticks = 30000;  // 5 minutes, 30 m commanded
  controller::SensorFrame frame;
  for (int t = 0; t < ticks; ++t) world.Step(cmd);
  const double commanded = 0.1 * ticks * kTickS;
  const double minutes = ticks * kTickS / 60.0;
  for (int i = 0; i < n; ++i) {
    const DriveErrors& e = world.errors(i);
    const double battery_mean = 1.0 - e.battery_fade_per_min * 0.5 * minutes;
    const double predicted = e.distance_scale * battery_mean * e.loop_period_ratio;
    const double ratio = world.true_distance_m(i) / commanded;
    // Wheel noise: sd sqrt(slip * d / 2) / d on the mean of two wheels;
    // jitter: 0.05 / sqrt(ticks); curvature of the path shortens the chord
    // slightly (true_distance is the path length, so it does not).
    ASSERT_EQ(world.blocked_ticks(i), 0u) << i << " met something at " << world.pose(i).x_m << ", " << world.pose(i).y_m;
    EXPECT_NEAR(ratio, predicted, 0.002 * predicted) << i;
    // The believed scale (commanded / true) is what the thesis's robot sees.
    EXPECT_GT(commanded / world.true_distance_m(i), 1.05) << i;
    world.Sense(i, frame);
    // The step counters see the speed calibration and battery, not the diameters or jitter.
    const double steps_m = 0.5 * ((*frame.steps)[0] + (*frame.steps)[1]) * 2 * M_PI * 0.0205 / 1000;
    EXPECT_NEAR(steps_m / commanded, predicted, 0.02 * predicted) << i;
  }
}

}  // namespace
}  // namespace swarm::sim
