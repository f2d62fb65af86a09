#include "robot_agent/controller/random_walk.h"

#include <cmath>

#include <gtest/gtest.h>

#include "common/angles.h"

namespace swarm::controller {
namespace {

// Mean resultant length R = |E[exp(i theta)]| of the wrapped Cauchy is rho
// (its defining property). With N = 200000 samples the standard error of
// mean(cos theta) is sqrt((1 - rho^2) / (2N)) at most ~0.0016; 0.01 is >6 sigma.
class WrappedCauchyTest : public ::testing::TestWithParam<double> {};

TEST_P(WrappedCauchyTest, MeanResultantLengthIsRho) {
  const double rho = GetParam();
  Rng rng(1234);
  constexpr int kN = 200000;
  double sum_cos = 0.0, sum_sin = 0.0;
  for (int i = 0; i < kN; ++i) {
    const double theta = SampleWrappedCauchyRad(rho, 0.0, rng);
    ASSERT_GT(theta, -kPi);
    ASSERT_LT(theta, kPi);
    sum_cos += std::cos(theta);
    sum_sin += std::sin(theta);
  }
  EXPECT_NEAR(std::hypot(sum_cos, sum_sin) / kN, rho, 0.01);
  EXPECT_NEAR(sum_sin / kN, 0.0, 0.01);  // symmetric: no turning bias
}

INSTANTIATE_TEST_SUITE_P(ThesisRhos, WrappedCauchyTest, ::testing::Values(0.97, 0.5, 0.1));

TEST(WrappedCauchy, DeadBandMapsSmallTurnsToExactlyZero) {
  const double dead_band = DegToRad(5.0);
  Rng with_band(99), without_band(99);
  constexpr int kN = 50000;
  int zeros = 0, small_raw = 0;
  for (int i = 0; i < kN; ++i) {
    const double banded = SampleWrappedCauchyRad(0.97, dead_band, with_band);
    const double raw = SampleWrappedCauchyRad(0.97, 0.0, without_band);
    if (std::abs(raw) < dead_band) {
      ++small_raw;
      EXPECT_EQ(banded, 0.0);
    } else {
      EXPECT_EQ(banded, raw);  // outside the band: unchanged
    }
    if (banded == 0.0) ++zeros;
  }
  EXPECT_EQ(zeros, small_raw);
  // rho = 0.97 is very concentrated: P(|theta| < 5 deg) = (2/pi) atan(tan(2.5 deg) (1+rho)/(1-rho))
  // ~ 0.79. Binomial sd over 50000 draws ~ 0.002.
  const double expected = 2.0 / kPi * std::atan(std::tan(DegToRad(2.5)) * 1.97 / 0.03);
  EXPECT_NEAR(static_cast<double>(zeros) / kN, expected, 0.01);
}

// Clamped exponential: with lambda = 0.15, [0.07, 0.5] m:
//   P(at min) = 1 - exp(-0.07/0.15), P(at max) = exp(-0.5/0.15),
//   mean = lambda (exp(-min/lambda) - exp(-max/lambda)) + min   (E[clamp]).
TEST(StepLength, FollowsTheClampedExponential) {
  const double lambda = 0.15, lo = 0.07, hi = 0.50;
  Rng rng(7);
  constexpr int kN = 200000;
  int at_min = 0, at_max = 0;
  double sum = 0.0;
  for (int i = 0; i < kN; ++i) {
    const double d = SampleStepLengthM(lambda, lo, hi, rng);
    ASSERT_GE(d, lo);
    ASSERT_LE(d, hi);
    if (d == lo) ++at_min;
    if (d == hi) ++at_max;
    sum += d;
  }
  const double p_min = 1.0 - std::exp(-lo / lambda);  // ~0.373
  const double p_max = std::exp(-hi / lambda);         // ~0.0357
  const double mean = lambda * (std::exp(-lo / lambda) - std::exp(-hi / lambda)) + lo;
  // Binomial sd: sqrt(p(1-p)/N) ~ 0.0011 and 0.0004; step sd ~0.1 m / sqrt(N) ~ 0.0002 m.
  EXPECT_NEAR(static_cast<double>(at_min) / kN, p_min, 0.006);
  EXPECT_NEAR(static_cast<double>(at_max) / kN, p_max, 0.003);
  EXPECT_NEAR(sum / kN, mean, 0.0015);
}

TEST(StepLength, SameSeedSameSequence) {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(SampleStepLengthM(0.15, 0.07, 0.5, a), SampleStepLengthM(0.15, 0.07, 0.5, b));
  }
}

}  // namespace
}  // namespace swarm::controller
