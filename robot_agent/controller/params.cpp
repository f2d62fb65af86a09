// Validate(): the one place ControllerParams are checked (at the edge: the
// Controller constructor, and the agent / ground station before a trial).
// The per-field rules are the table's (params_table.h); the rules between
// fields are here.
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "robot_agent/controller/controller.h"
#include "robot_agent/controller/params_table.h"

namespace swarm::controller {
namespace {

[[noreturn]] void Fail(const char* field, double value, const char* rule) {
  std::ostringstream msg;
  msg << "ControllerParams." << field << " = " << value << ": " << rule;
  throw std::invalid_argument(msg.str());
}

// The comparisons are written so that NaN fails every check.
void CheckRule(const ParamField& field, const Params& p) {
  const ParamRule& r = field.rule;
  if (r.below == nullptr) return;
  const double v = field.get(p);
  const bool above_lo = r.lo_open ? v > r.lo : v >= r.lo;
  if (!above_lo || !std::isfinite(v)) Fail(field.name, v, r.below);
  const bool below_hi = r.hi_open ? v < r.hi : v <= r.hi;
  if (!below_hi) Fail(field.name, v, r.above);
}

// The rules between fields, checked right after the last field they involve.
void CheckAcross(std::string_view field, const Params& p) {
  if (field == "step_max_m" && p.step_min_m > p.step_max_m) {
    Fail("step_min_m", p.step_min_m, "must be <= step_max_m");
  }
  if (field == "braitenberg_gain" && p.repel_method == wire::RepelMethod::kBraitenberg &&
      !(p.braitenberg_gain > 0.0)) {
    Fail("braitenberg_gain", p.braitenberg_gain, "must be > 0 when repel_method is Braitenberg");
  }
}

}  // namespace

void Validate(const Params& p) {
  for (const ParamField& field : ControllerParamFields()) {
    CheckRule(field, p);
    CheckAcross(field.name, p);
  }
}

}  // namespace swarm::controller
