// The ControllerParams fields as one table: each field's name, unit, the range
// a trial spec may give it and the rule Validate() enforces. Validate()
// (params.cpp), the trial-spec loader (spec/spec_loader.cpp) and the named
// values of the log (spec/controller_params_io.cpp) all read it, so a field's
// name, unit and limits are written once.
#pragma once

#include <cstdint>
#include <span>

#include "idl/wire_types.h"

namespace swarm::controller {

using Params = wire::ControllerParams;

enum class ParamKind : uint8_t { kReal, kInteger, kEnum, kBool };

// The SI unit of a field's value. A trial spec gives a field with a unit
// under its key stem plus a unit suffix (impact_range_mm), converted to this.
enum class ParamUnit : uint8_t { kNone, kMetre, kRadian, kRadianPerSecond, kMetrePerSecond, kSecond };

// Validate()'s rule: lo < value (lo_open) or lo <= value, value finite, and
// value < hi (hi_open) or value <= hi. `below` is the message's rule when the
// first part fails (also for NaN and infinities), `above` when the last does.
// below == nullptr: not checked (booleans).
struct ParamRule {
  double lo = 0.0;
  bool lo_open = false;
  double hi = 0.0;
  bool hi_open = false;
  const char* below = nullptr;
  const char* above = nullptr;
};

struct ParamField {
  const char* name;      // the IDL field name, unit in its suffix ("step_lambda_m")
  const char* spec_key;  // the trial spec's key: the stem before the unit suffix
                         // for fields with a unit ("step_lambda"), else the key
  ParamKind kind;
  ParamUnit unit;
  double spec_min;  // closed range a trial spec may give, in the SI unit
  double spec_max;  // (kReal, kInteger)
  ParamRule rule;
  // kEnum: the IDL enumerator names without prefix, in enumerator order
  // ("TURN_BACK", ...); a trial spec spells them in lower case ("turn_back").
  std::span<const char* const> enumerators;
  double (*get)(const Params&);       // the value as a number (enums: enumerator value, bools: 0/1)
  void (*set)(Params&, double value);  // the inverse of get
};

// Every ControllerParams field, in IDL order.
std::span<const ParamField> ControllerParamFields();

}  // namespace swarm::controller
