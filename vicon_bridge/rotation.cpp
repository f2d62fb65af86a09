#include "vicon_bridge/rotation.h"

#include <cmath>

#include "common/angles.h"

namespace swarm::vicon {
namespace {

Quaternion Multiply(const Quaternion& a, const Quaternion& b) {
  return Quaternion{
      a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
      a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
  };
}

}  // namespace

Quaternion QuaternionFromViconEulerXyz(double rx_rad, double ry_rad, double rz_rad) {
  const Quaternion qx{std::sin(rx_rad / 2), 0.0, 0.0, std::cos(rx_rad / 2)};
  const Quaternion qy{0.0, std::sin(ry_rad / 2), 0.0, std::cos(ry_rad / 2)};
  const Quaternion qz{0.0, 0.0, std::sin(rz_rad / 2), std::cos(rz_rad / 2)};
  // R = Rx * Ry * Rz  <=>  q = qx * qy * qz.
  Quaternion q = Multiply(Multiply(qx, qy), qz);
  // q and -q are the same rotation; pick w >= 0 so equal rotations compare equal.
  if (q.w < 0) q = Quaternion{-q.x, -q.y, -q.z, -q.w};
  return q;
}

double YawFromQuaternion(const Quaternion& q) {
  // First column of R: the body x axis in world coordinates. Its heading
  // (common::QuaternionYaw, the same atan2) is undefined when it is vertical.
  const double r00 = 1.0 - 2.0 * (q.y * q.y + q.z * q.z);
  const double r10 = 2.0 * (q.x * q.y + q.w * q.z);
  if (std::hypot(r00, r10) < 1e-12) return 0.0;
  return QuaternionYaw(q.x, q.y, q.z, q.w);
}

void RotateVector(const Quaternion& q, const double v[3], double out[3]) {
  // v' = v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z).
  const double ux = q.x, uy = q.y, uz = q.z;
  const double cx = uy * v[2] - uz * v[1];
  const double cy = uz * v[0] - ux * v[2];
  const double cz = ux * v[1] - uy * v[0];
  out[0] = v[0] + 2.0 * (q.w * cx + uy * cz - uz * cy);
  out[1] = v[1] + 2.0 * (q.w * cy + uz * cx - ux * cz);
  out[2] = v[2] + 2.0 * (q.w * cz + ux * cy - uy * cx);
}

}  // namespace swarm::vicon
