#include "ground_station/cli/json_lines.h"

#include <type_traits>
#include <vector>

#include "common/json_writer.h"
#include "idl/wire_names.h"
#include "spec/controller_params_io.h"

namespace swarm::cli {

namespace {

using json::JsonWriter;

void Fields(JsonWriter& j, const auto& s);

// One field value, after its key: enums by name, unsigned counters as JSON
// integers (they fit int64: sequence numbers and ids far below 2^63 in
// practice), nested structs as objects, sequences and arrays as arrays.
template <typename T>
void Value(JsonWriter& j, const T& v) {
  if constexpr (std::is_same_v<T, bool>) {
    j.Bool(v);
  } else if constexpr (std::is_enum_v<T>) {
    j.String(wire::EnumName(v));
  } else if constexpr (std::is_integral_v<T>) {
    j.Int(static_cast<int64_t>(v));
  } else if constexpr (std::is_floating_point_v<T>) {
    j.Number(v);
  } else if constexpr (std::is_same_v<T, std::string>) {
    j.String(v);
  } else if constexpr (std::is_same_v<T, wire::ControllerParams>) {
    j.Raw(spec::ControllerParamsJson(v));  // the log's params_json text
  } else if constexpr (requires { v.begin(); }) {
    j.BeginArray();
    for (const auto& e : v) Value(j, e);
    j.EndArray();
  } else {
    j.BeginObject();
    Fields(j, v);
    j.EndObject();
  }
}

void Fields(JsonWriter& j, const auto& s) {
  wire::ForEachField(s, [&j](const char* name, const auto& v) {
    j.Key(name);
    Value(j, v);
  });
}

// {"topic":..., "recv_ns":..., then the sample's fields}.
std::string Line(const char* topic, int64_t recv_ns, const auto& s) {
  JsonWriter j;
  j.BeginObject().Field("topic", topic).IntField("recv_ns", recv_ns);
  Fields(j, s);
  return j.EndObject().Take();
}

}  // namespace

std::string ToJson(const wire::TrialCommand& s, int64_t recv_ns) { return Line("swarm/trial", recv_ns, s); }
std::string ToJson(const wire::AgentStatus& s, int64_t recv_ns) { return Line("swarm/status", recv_ns, s); }
std::string ToJson(const wire::Telemetry& s, int64_t recv_ns) { return Line("swarm/telemetry", recv_ns, s); }
std::string ToJson(const wire::RobotEvent& s, int64_t recv_ns) { return Line("swarm/events", recv_ns, s); }
std::string ToJson(const wire::MocapPose& s, int64_t recv_ns) { return Line("mocap/pose", recv_ns, s); }
std::string ToJson(const wire::VirtualProximity& s, int64_t recv_ns) { return Line("sim/virtual_ir", recv_ns, s); }

}  // namespace swarm::cli
