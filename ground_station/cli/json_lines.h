// One JSON object per sample, for `swarm-gs echo TOPIC` (JSON lines: one
// object per line, field names as in the IDL, enums as enumerator names
// without prefix, SI units). `recv_ns` (the local receive time) is added.
#pragma once

#include <cstdint>
#include <string>

#include "idl/wire_types.h"

namespace swarm::cli {

std::string ToJson(const wire::TrialCommand& s, int64_t recv_ns);
std::string ToJson(const wire::AgentStatus& s, int64_t recv_ns);
std::string ToJson(const wire::Telemetry& s, int64_t recv_ns);
std::string ToJson(const wire::RobotEvent& s, int64_t recv_ns);
std::string ToJson(const wire::MocapPose& s, int64_t recv_ns);
std::string ToJson(const wire::VirtualProximity& s, int64_t recv_ns);

}  // namespace swarm::cli
