// ControllerParams as named values: for the log's trial_params table, the
// params_json columns and `swarm-gs echo`. Names are the IDL field names (SI
// units in the suffix); enums are their enumerator names without prefix.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "idl/wire_types.h"

namespace swarm::spec {

// (name, value) for every field, in IDL order. Numbers use round-trip
// precision; enums are e.g. "TURN_BACK", booleans "true"/"false".
std::vector<std::pair<std::string, std::string>> ControllerParamsFields(const wire::ControllerParams& params);

// {"rho":0.97,...,"repel_method":"TURN_BACK",...}
std::string ControllerParamsJson(const wire::ControllerParams& params);

// Enumerator names without their IDL prefix ("TURN_BACK", "MOVING", ...).
const char* RepelMethodName(wire::RepelMethod v);
const char* OdometryModeName(wire::OdometryMode v);
const char* CollisionOffsetName(wire::CollisionOffset v);
const char* DebounceModeName(wire::DebounceMode v);
const char* BannedTurnName(wire::BannedTurn v);
const char* DeadEndEscapeName(wire::DeadEndEscape v);
const char* FsmStateName(wire::FsmState v);
const char* EventKindName(wire::EventKind v);
const char* ObstacleKindName(wire::ObstacleKind v);
const char* CameraClassName(wire::CameraClass v);
const char* TrialActionName(wire::TrialAction v);
const char* AgentKindName(wire::AgentKind v);
const char* AgentStateName(wire::AgentState v);

// The same names overloaded on the type, for code that goes over every
// field of a struct (wire::ForEachField).
const char* EnumName(wire::RepelMethod v);
const char* EnumName(wire::OdometryMode v);
const char* EnumName(wire::CollisionOffset v);
const char* EnumName(wire::DebounceMode v);
const char* EnumName(wire::BannedTurn v);
const char* EnumName(wire::DeadEndEscape v);
const char* EnumName(wire::FsmState v);
const char* EnumName(wire::EventKind v);
const char* EnumName(wire::ObstacleKind v);
const char* EnumName(wire::CameraClass v);
const char* EnumName(wire::TrialAction v);
const char* EnumName(wire::AgentKind v);
const char* EnumName(wire::AgentState v);

// Inverse of the *Name functions; false when `name` is not an enumerator.
bool ParseFsmState(const std::string& name, wire::FsmState* out);
bool ParseEventKind(const std::string& name, wire::EventKind* out);
bool ParseObstacleKind(const std::string& name, wire::ObstacleKind* out);
bool ParseCameraClass(const std::string& name, wire::CameraClass* out);

// JSON helpers: a quoted, escaped string (json::JsonQuote); a number with
// round-trip precision (non-finite numbers become null). JsonNumber keeps its
// printf "%g" form (0.0001, 100000), not json::JsonNumber's shortest to_chars
// form (1e-04, 1e+05): it is what the log's trial_params values and
// params_json columns have always held. New JSON documents should use
// json::JsonWriter.
std::string JsonString(const std::string& s);
std::string JsonNumber(double v);

}  // namespace swarm::spec
