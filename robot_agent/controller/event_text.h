// A one-line text form of a controller event (enumerators by wire::LowerName).
// Used by the golden-trace test (byte-identical comparison), the agent's
// logs and the replay tools. Fixed format: changing it means regenerating
// testdata/golden_trace.txt (see README.md).
#pragma once

#include <cstdint>
#include <string>

#include "idl/wire_types.h"
#include "robot_agent/controller/controller.h"

namespace swarm::controller {

// "tick=<tick> <kind> pose=<x>,<y>,<yaw> point=<x>,<y> obstacle=<k>
//  camera=<c> sensor=<s> angle=<rad> memory=<n>" with metres and radians
// printed with 6 decimals (micrometres and microradians).
std::string EventToText(uint64_t tick, const Event& event);

}  // namespace swarm::controller
