#include "spec/controller_params_io.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "common/json_writer.h"
#include "robot_agent/controller/params_table.h"

namespace swarm::spec {

namespace {

template <typename E, size_t N>
const char* NameOf(E v, const char* const (&names)[N]) {
  const auto i = static_cast<size_t>(v);
  return i < N ? names[i] : "INVALID";
}

template <typename E, size_t N>
bool Parse(const std::string& name, const char* const (&names)[N], E* out) {
  for (size_t i = 0; i < N; ++i) {
    if (name == names[i]) {
      *out = static_cast<E>(i);
      return true;
    }
  }
  return false;
}

// Order = the IDL enumerators' order.
// The ControllerParams enums' names are the params table's (params_table.h).
constexpr auto& kRepel = controller::kRepelMethodNames;
constexpr auto& kOdom = controller::kOdometryModeNames;
constexpr auto& kOffset = controller::kCollisionOffsetNames;
constexpr auto& kDebounce = controller::kDebounceModeNames;
constexpr auto& kBannedTurn = controller::kBannedTurnNames;
constexpr auto& kEscape = controller::kDeadEndEscapeNames;
const char* const kFsm[] = {"CHOOSE_ANGLE", "TURNING",     "CHOOSE_STEP", "MOVING",     "DEBOUNCE",
                            "FACE_OBSTACLE", "CAMERA_WAIT", "REPEL_TURN",  "REPEL_MOVE", "STOPPED"};
const char* const kEvent[] = {"OBSTACLE_CONFIRMED", "CAMERA_RESULT",  "POINT_STORED", "POINT_DUPLICATE",
                              "POINT_ESCAPED",      "POINT_FORGOTTEN", "REPEL_OBSTACLE", "REPEL_BANNED",
                              "TRIAL_START",        "TRIAL_STOP",      "AGENT_LOST",     "FAULT",
                              "HANDOVER"};
const char* const kObstacle[] = {"UNKNOWN", "ROBOT", "BOUNDARY"};
const char* const kCamera[] = {"NONE", "ROBOT", "BOUNDARY", "NEITHER"};
const char* const kAction[] = {"PREPARE", "START", "STOP", "ABORT"};
const char* const kKind[] = {"REAL", "SIM"};
const char* const kState[] = {"IDLE", "READY", "RUNNING", "FINISHED", "FAULT"};

std::string Num(double v) { return JsonNumber(v); }

}  // namespace

// FooName and EnumName of each enum Foo, from its names table.
#define SWARM_ENUM_NAME(Type, names)                                 \
  const char* Type##Name(wire::Type v) { return NameOf(v, names); } \
  const char* EnumName(wire::Type v) { return NameOf(v, names); }
SWARM_ENUM_NAME(RepelMethod, kRepel)
SWARM_ENUM_NAME(OdometryMode, kOdom)
SWARM_ENUM_NAME(CollisionOffset, kOffset)
SWARM_ENUM_NAME(DebounceMode, kDebounce)
SWARM_ENUM_NAME(BannedTurn, kBannedTurn)
SWARM_ENUM_NAME(DeadEndEscape, kEscape)
SWARM_ENUM_NAME(FsmState, kFsm)
SWARM_ENUM_NAME(EventKind, kEvent)
SWARM_ENUM_NAME(ObstacleKind, kObstacle)
SWARM_ENUM_NAME(CameraClass, kCamera)
SWARM_ENUM_NAME(TrialAction, kAction)
SWARM_ENUM_NAME(AgentKind, kKind)
SWARM_ENUM_NAME(AgentState, kState)
#undef SWARM_ENUM_NAME

bool ParseFsmState(const std::string& name, wire::FsmState* out) { return Parse(name, kFsm, out); }
bool ParseEventKind(const std::string& name, wire::EventKind* out) { return Parse(name, kEvent, out); }
bool ParseObstacleKind(const std::string& name, wire::ObstacleKind* out) { return Parse(name, kObstacle, out); }
bool ParseCameraClass(const std::string& name, wire::CameraClass* out) { return Parse(name, kCamera, out); }

std::string JsonString(const std::string& s) { return json::JsonQuote(s); }
std::string JsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  // Prefer the shortest form that round-trips.
  for (int prec = 6; prec < 17; ++prec) {
    char shorter[32];
    std::snprintf(shorter, sizeof shorter, "%.*g", prec, v);
    if (std::strtod(shorter, nullptr) == v) return shorter;
  }
  return buf;
}

// A field's value as the log has always written it: numbers with round-trip
// precision, integers in decimal, enumerators by name, booleans as words.
std::string FieldValue(const controller::ParamField& f, const wire::ControllerParams& p) {
  const double v = f.get(p);
  switch (f.kind) {
    case controller::ParamKind::kReal: return Num(v);
    case controller::ParamKind::kInteger: return std::to_string(static_cast<uint64_t>(v));
    case controller::ParamKind::kBool: return v != 0.0 ? "true" : "false";
    case controller::ParamKind::kEnum: break;
  }
  const auto i = static_cast<int64_t>(v);
  return i >= 0 && static_cast<size_t>(i) < f.enumerators.size() ? f.enumerators[i] : "INVALID";
}

std::vector<std::pair<std::string, std::string>> ControllerParamsFields(const wire::ControllerParams& p) {
  std::vector<std::pair<std::string, std::string>> fields;
  for (const controller::ParamField& f : controller::ControllerParamFields()) {
    fields.emplace_back(f.name, FieldValue(f, p));
  }
  return fields;
}

std::string ControllerParamsJson(const wire::ControllerParams& params) {
  json::JsonWriter w;
  w.BeginObject();
  for (const controller::ParamField& f : controller::ControllerParamFields()) {
    w.Key(f.name);
    const std::string value = FieldValue(f, params);
    if (f.kind == controller::ParamKind::kEnum) {
      w.String(value);
    } else {
      w.Raw(value);
    }
  }
  w.EndObject();
  return w.Take();
}

}  // namespace swarm::spec
