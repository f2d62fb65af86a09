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

// JSON helpers: a quoted, escaped string (json::JsonQuote); a number with
// round-trip precision (non-finite numbers become null). JsonNumber keeps its
// printf "%g" form (0.0001, 100000), not json::JsonNumber's shortest to_chars
// form (1e-04, 1e+05): it is what the log's trial_params values and
// params_json columns have always held. New JSON documents should use
// json::JsonWriter.
std::string JsonString(const std::string& s);
std::string JsonNumber(double v);

}  // namespace swarm::spec
