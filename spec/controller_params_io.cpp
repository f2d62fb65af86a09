#include "spec/controller_params_io.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "common/json_writer.h"
#include "robot_agent/controller/params_table.h"

namespace swarm::spec {

namespace {

std::string Num(double v) { return JsonNumber(v); }

}  // namespace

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
