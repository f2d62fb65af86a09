#include "sim_agents/ir_model.h"

#include <cmath>

#include <gtest/gtest.h>

namespace swarm::sim {
namespace {

TEST(IrModel, TableValuesAndInterpolation) {
  const IrModel ir(0.0);
  EXPECT_DOUBLE_EQ(ir.MeanValue(0.0), 4095);
  EXPECT_DOUBLE_EQ(ir.MeanValue(0.01), 1466);
  EXPECT_DOUBLE_EQ(ir.MeanValue(0.03), 235);
  EXPECT_DOUBLE_EQ(ir.MeanValue(0.07), 67);
  EXPECT_DOUBLE_EQ(ir.MeanValue(0.025), 0.5 * (384 + 235));
  EXPECT_DOUBLE_EQ(ir.RelativeNoise(0.045), 0.5 * (0.029 + 0.042));
  // Past the table the last slope (37 per cm) runs down to 0.
  EXPECT_NEAR(ir.max_range_m(), 0.07 + 67.0 / 3700.0, 1e-12);
  EXPECT_EQ(ir.Exact(0.1), 0);
  EXPECT_EQ(ir.Exact(0.075), static_cast<uint16_t>(std::lround(67 - 3700 * 0.005)));
  // The thesis's threshold 200 falls at about 3.5 cm.
  EXPECT_GT(ir.Exact(0.034), 200);
  EXPECT_LT(ir.Exact(0.036), 200);
}

TEST(IrModel, SampleIsTheLookUpTableOfTheMean) {
  const IrModel ir(0.0);
  Rng rng(1);
  for (double d = 0.0; d < 0.09; d += 0.00037) {
    EXPECT_NEAR(ir.Sample(d, rng), ir.MeanValue(d), 0.5 + std::fabs(ir.MeanValue(d + 5e-5) - ir.MeanValue(d)) + 1)
        << d;
  }
}

TEST(IrModel, RelativeNoiseMatchesTable) {
  const IrModel ir(1.0);
  Rng rng(7);
  for (double d : {0.02, 0.03, 0.05}) {
    const int n = 20000;
    double sum = 0, sum2 = 0;
    for (int k = 0; k < n; ++k) {
      const double v = ir.Sample(d, rng);
      sum += v;
      sum2 += v * v;
    }
    const double mean = sum / n;
    const double sd = std::sqrt(sum2 / n - mean * mean);
    const double want_sd = ir.MeanValue(d) * ir.RelativeNoise(d);
    EXPECT_NEAR(mean, ir.MeanValue(d), 4 * want_sd / std::sqrt(n) + 0.5) << d;
    // sd of a sample sd ~ sd / sqrt(2n) = 0.5 %; rounding adds ~0.29 counts.
    EXPECT_NEAR(sd, want_sd, 0.05 * want_sd + 0.3) << d;
  }
}

}  // namespace
}  // namespace swarm::sim
