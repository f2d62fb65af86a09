// Text names of the controller's enums and a one-line text form of an event.
// Used by the golden-trace test (byte-identical comparison), the agent's
// logs and the replay tools. Fixed format: changing it means regenerating
// testdata/golden_trace.txt (see README.md).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "idl/wire_types.h"
#include "robot_agent/controller/controller.h"

namespace swarm::controller {

std::string_view EventKindName(wire::EventKind kind);        // "obstacle_confirmed", ...
std::string_view FsmStateName(wire::FsmState state);         // "moving", ...
std::string_view ObstacleKindName(wire::ObstacleKind kind);  // "unknown", "robot", "boundary"
std::string_view CameraClassName(wire::CameraClass camera);  // "none", "robot", "boundary", "neither"

// "tick=<tick> <kind> pose=<x>,<y>,<yaw> point=<x>,<y> obstacle=<k>
//  camera=<c> sensor=<s> angle=<rad> memory=<n>" with metres and radians
// printed with 6 decimals (micrometres and microradians).
std::string EventToText(uint64_t tick, const Event& event);

}  // namespace swarm::controller
