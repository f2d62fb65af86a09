#include "vicon_bridge/rotation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace swarm::vicon {
namespace {

constexpr double kPi = std::numbers::pi;

void ExpectVec(const double a[3], double x, double y, double z) {
  EXPECT_NEAR(a[0], x, 1e-12);
  EXPECT_NEAR(a[1], y, 1e-12);
  EXPECT_NEAR(a[2], z, 1e-12);
}

TEST(Rotation, ZeroIsIdentity) {
  const Quaternion q = QuaternionFromViconEulerXyz(0, 0, 0);
  EXPECT_DOUBLE_EQ(q.w, 1.0);
  EXPECT_DOUBLE_EQ(q.x, 0.0);
  EXPECT_DOUBLE_EQ(YawFromQuaternion(q), 0.0);
}

TEST(Rotation, NinetyDegreesAboutZ) {
  const Quaternion q = QuaternionFromViconEulerXyz(0, 0, kPi / 2);
  EXPECT_NEAR(q.z, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(q.w, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(YawFromQuaternion(q), kPi / 2, 1e-12);
  const double x[3] = {1, 0, 0};
  double out[3];
  RotateVector(q, x, out);
  ExpectVec(out, 0, 1, 0);  // counter-clockwise: body x -> world y
}

TEST(Rotation, ElementaryRotationsAreRightHanded) {
  const double y[3] = {0, 1, 0}, z[3] = {0, 0, 1};
  double out[3];
  RotateVector(QuaternionFromViconEulerXyz(kPi / 2, 0, 0), y, out);
  ExpectVec(out, 0, 0, 1);  // Rx(90): y -> z
  RotateVector(QuaternionFromViconEulerXyz(0, kPi / 2, 0), z, out);
  ExpectVec(out, 1, 0, 0);  // Ry(90): z -> x
}

TEST(Rotation, OrderIsRxRyRz) {
  // R = Rx(90) * Ry(0) * Rz(90): body x -> Rz -> y -> Rx -> z.
  // The other order (Rz * Rx) would give body x -> world y.
  const Quaternion q = QuaternionFromViconEulerXyz(kPi / 2, 0, kPi / 2);
  const double x[3] = {1, 0, 0};
  double out[3];
  RotateVector(q, x, out);
  ExpectVec(out, 0, 0, 1);

  // R = Rx(a) Ry(b) Rz(c) applied to body z: Rz leaves z, Ry(b) z -> (sin b, 0, cos b),
  // Rx(a) -> (sin b, -sin a cos b, cos a cos b).
  const double a = 0.3, b = -0.7, c = 1.1;
  const double zb[3] = {0, 0, 1};
  RotateVector(QuaternionFromViconEulerXyz(a, b, c), zb, out);
  ExpectVec(out, std::sin(b), -std::sin(a) * std::cos(b), std::cos(a) * std::cos(b));
}

TEST(Rotation, YawOfFlatObjectEqualsRzAndIsWrapped) {
  for (double rz : {-3.0, -1.0, 0.0, 0.5, 2.0, 3.1}) {
    EXPECT_NEAR(YawFromQuaternion(QuaternionFromViconEulerXyz(0, 0, rz)), rz, 1e-12) << rz;
  }
  EXPECT_NEAR(YawFromQuaternion(QuaternionFromViconEulerXyz(0, 0, 3 * kPi / 2)), -kPi / 2, 1e-12);
}

TEST(Rotation, YawIsHeadingOfBodyXUnderTilt) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> tilt(-0.4, 0.4), heading(-3.0, 3.0);
  for (int i = 0; i < 100; ++i) {
    const Quaternion q = QuaternionFromViconEulerXyz(tilt(rng), tilt(rng), heading(rng));
    const double x[3] = {1, 0, 0};
    double out[3];
    RotateVector(q, x, out);
    EXPECT_NEAR(YawFromQuaternion(q), std::atan2(out[1], out[0]), 1e-12);
    EXPECT_NEAR(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w, 1.0, 1e-12);
    EXPECT_GE(q.w, 0.0);
  }
}

}  // namespace
}  // namespace swarm::vicon
