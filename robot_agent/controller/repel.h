// Turning to face an obstacle and the repel methods (thesis §3.2 state 3.b,
// §3.3 state 5.a, appendix 8.1 repelgeneral). Angles are turns relative to the
// current heading, rad, counter-clockwise (left) positive.
#pragma once

#include <array>
#include <cstdint>

#include "idl/wire_types.h"
#include "robot_agent/controller/rng.h"

namespace swarm::controller {

// Table 3-1: the turn that faces the obstacle seen by `sensor` (0: 0, 1: right
// 60 deg, 2: right 90, 5: left 90, 6: left 60, 7: 0). Back sensors 3 and 4
// (never detections) give 0.
double FaceTurnRad(int sensor);

// Heading-concerning repel (thesis Figure 2-2, beta = pi - 2 alpha): alpha is
// the obstacle's bearing relative to the travel heading, |alpha| <= pi/2. The
// returned turn reflects the heading off the obstacle like a ball off a wall:
// an obstacle on the left (alpha > 0) turns the robot right by pi - 2 alpha,
// one on the right turns it left by pi - 2|alpha|; dead ahead turns left by pi.
// The smaller |alpha|, the larger the turn; after it the obstacle lies at
// pi - |alpha| >= pi/2 from the new heading, so it is behind the robot.
double HeadingConcerningTurnRad(double alpha_rad);

// The banned-area repel turn (state 5.a) for a remembered point at
// `bearing_rad` (FindBanned's BannedHit::bearing_rad for the rule):
//   kReflect   HeadingConcerningTurnRad: Figure 2-2's beta = pi - 2 alpha,
//              "the smaller the included angle, the larger the repel angle" (§3.2)
//   kTangent   -2 alpha, away from the point: "the larger the included angle
//              ..., the more the robot will turn" (§3.3 5.a)
//   kAppendix  avoidbannedarea(): with the absolute A in whole degrees,
//              180 - 2A for A > 0, else -180 - 2A, wrapped, whole degrees
double BannedRepelTurnRad(wire::BannedTurn rule, double bearing_rad);

// Appendix 8.1 repelgeneral(): fixed turn per sensor, applied after facing
// (0: -90, 1: -120, 2: -90, 5: +90, 6: +120, 7: +90 deg).
double SensorTableTurnRad(int sensor);

// The turn of an obstacle repel, chosen after the robot has turned to face
// the obstacle (so "opposite the obstacle" is a turn of pi). `sensor` is the
// confirmed sensor, whose face turn gives the obstacle's bearing relative to
// the travel heading. Result wrapped to [-pi, pi). Not for kBraitenberg,
// which has no planned angle (see BraitenbergWheels).
//   kTurnBack:    pi + U(-jitter, +jitter)
//   kRandomRange: pi + U(-width/2, +width/2)
//   kHeading:     HeadingConcerningTurnRad(face) - face
//   kSensorTable: SensorTableTurnRad(sensor)
double ObstacleRepelTurnRad(const wire::ControllerParams& params, int sensor, Rng& rng);

// Heading-concerning repel only for an obstacle within 90 deg of the heading
// (Figure 2-2: "When alpha is large than 90 degrees (absolute value), meaning
// the robot is not going towards the boundary, no repelling behaviour will be
// activated"): false for kHeading and a sensor whose face turn is >= 90 deg
// (IR2, IR5), unless params.heading_side_repel (the rule before Figure 2-2
// was followed: every confirmed detection repels); true otherwise.
bool RepelsObstacleAt(const wire::ControllerParams& params, int sensor);

// Braitenberg repel (thesis Figure 2-3; weights of appendix 8.1's
// avoid_weightleft/right): wheel speeds, m/s, from the weighted raw IR values,
// each clamped to +/- max_wheel_m_s. Obstacles on the right (sensors 0-2)
// drive the left wheel back and the right wheel forward: the robot turns
// left, away. When the weighted sum cancels (an obstacle dead ahead) it turns
// left in place at max_wheel_m_s.
struct WheelSpeeds {
  double left_m_s = 0.0;
  double right_m_s = 0.0;
};
WheelSpeeds BraitenbergWheels(const std::array<uint16_t, 8>& ir, double gain, double max_wheel_m_s);

}  // namespace swarm::controller
