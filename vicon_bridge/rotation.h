// Orientation conversions for Vicon Tracker's "Euler XYZ" rotation.
//
// Convention (the Vicon DataStream SDK's EulerXYZ, which the UDP object stream
// carries): with angles (rx, ry, rz) in radians, the rotation from the object
// frame B to the mocap world frame W is
//
//     R_WB = Rx(rx) * Ry(ry) * Rz(rz)
//
// i.e. intrinsic rotations about x, then the new y, then the new z (the same
// as extrinsic z, then y, then x). A point p_B on the object is at
// p_W = R_WB * p_B + t_W. Rx, Ry, Rz are the right-handed elementary
// rotations (counter-clockwise looking down the axis).
//
// Yaw is the heading of the object's x axis projected on the world x-y
// plane, atan2(R_WB(1,0), R_WB(0,0)) in (-pi, pi]. For an object lying flat
// (rx = ry = 0) it equals rz; with tilt it does not, which is why yaw is
// taken from the full rotation and not from rz.
#pragma once

namespace swarm::vicon {

// Unit quaternion, Hamilton convention, (x, y, z, w) with w >= 0.
struct Quaternion {
  double x = 0.0, y = 0.0, z = 0.0;  // vector part: sin(angle / 2) * unit axis
  double w = 1.0;                    // scalar part: cos(angle / 2)
};

Quaternion QuaternionFromViconEulerXyz(double rx_rad, double ry_rad, double rz_rad);

// Heading of the body x axis in the world x-y plane, radians in (-pi, pi].
// Returns 0 if the x axis points straight up or down (heading undefined).
double YawFromQuaternion(const Quaternion& q_WB);

// v_W = R(q_WB) * v_B; used by tests and by anyone checking the convention.
void RotateVector(const Quaternion& q_WB, const double v_B[3], double v_W[3]);

}  // namespace swarm::vicon
