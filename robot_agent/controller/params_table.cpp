#include "robot_agent/controller/params_table.h"

#include <limits>
#include <type_traits>

#include "common/angles.h"
#include "idl/wire_names.h"

namespace swarm::controller {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

template <auto Member>
double Get(const Params& p) {
  const auto v = p.*Member;
  if constexpr (std::is_enum_v<decltype(v)>) {
    return static_cast<int32_t>(v);
  } else {
    return static_cast<double>(v);
  }
}

template <auto Member>
void Set(Params& p, double value) {
  using T = std::remove_cvref_t<decltype(p.*Member)>;
  if constexpr (std::is_enum_v<T>) {
    p.*Member = static_cast<T>(static_cast<int32_t>(value));
  } else if constexpr (std::is_same_v<T, bool>) {
    p.*Member = value != 0.0;
  } else {
    p.*Member = static_cast<T>(value);
  }
}

// Validate()'s rules.
constexpr ParamRule kPositive{0.0, true, kInf, false, "must be > 0 and finite", nullptr};
constexpr ParamRule kNonNegative{0.0, false, kInf, false, "must be >= 0 and finite", nullptr};
constexpr ParamRule AtLeast(double lo, const char* text) { return {lo, false, kInf, false, text, nullptr}; }
constexpr ParamRule Within(double lo, bool lo_open, double hi, bool hi_open, const char* text) {
  return {lo, lo_open, hi, hi_open, text, text};
}
template <typename E, size_t N>
constexpr ParamRule Enumerators(const EnumNames<E, N>&) {
  return Within(0.0, false, static_cast<double>(N - 1), false, "unknown enum value");
}

template <auto Member>
constexpr ParamField Real(const char* name, const char* spec_key, ParamUnit unit, double spec_min, double spec_max,
                          ParamRule rule) {
  return {name, spec_key, ParamKind::kReal, unit, spec_min, spec_max, rule, {}, &Get<Member>, &Set<Member>};
}
template <auto Member>
constexpr ParamField Integer(const char* name, double spec_min, double spec_max, ParamRule rule) {
  return {name, name, ParamKind::kInteger, ParamUnit::kNone, spec_min, spec_max, rule, {}, &Get<Member>, &Set<Member>};
}
template <auto Member, typename E, size_t N>
constexpr ParamField Enum(const char* name, const char* spec_key, const EnumNames<E, N>& names) {
  return {name, spec_key, ParamKind::kEnum, ParamUnit::kNone, 0.0, 0.0, Enumerators(names), names.names,
          &Get<Member>, &Set<Member>};
}
template <auto Member>
constexpr ParamField Bool(const char* name) {
  return {name, name, ParamKind::kBool, ParamUnit::kNone, 0.0, 1.0, {}, {}, &Get<Member>, &Set<Member>};
}

using U = ParamUnit;
using P = Params;

// IDL order, which is also the order in which Validate() and the loader check
// (the first failing field is the one reported).
constexpr ParamField kFields[] = {
    Real<&P::rho>("rho", "rho", U::kNone, 0.0, 0.999999, Within(0.0, true, 1.0, true, "must be in (0, 1)")),
    Real<&P::dead_band_rad>("dead_band_rad", "dead_band", U::kRadian, 0.0, kPi,
                            Within(0.0, false, kPi, true, "must be in [0, pi)")),
    Real<&P::step_lambda_m>("step_lambda_m", "step_lambda", U::kMetre, 1e-3, 10.0, kPositive),
    Real<&P::step_min_m>("step_min_m", "step_min", U::kMetre, 0.0, 10.0, kPositive),
    Real<&P::step_max_m>("step_max_m", "step_max", U::kMetre, 1e-3, 10.0, kPositive),
    Real<&P::turn_rate_rad_s>("turn_rate_rad_s", "turn_rate", U::kRadianPerSecond, 1e-3, 8.0 * kPi, kPositive),
    Real<&P::speed_m_s>("speed_m_s", "speed", U::kMetrePerSecond, 1e-3, 1.0, kPositive),
    Integer<&P::ir_threshold>("ir_threshold", 1, 4095, AtLeast(1, "must be >= 1")),
    Integer<&P::debounce_ticks>("debounce_ticks", 1, 1000, AtLeast(1, "must be >= 1")),
    Integer<&P::camera_timeout_ticks>("camera_timeout_ticks", 1, 60000, AtLeast(1, "must be >= 1")),
    Real<&P::detect_range_m>("detect_range_m", "detect_range", U::kMetre, 0.0, 0.5, kNonNegative),
    Real<&P::robot_radius_m>("robot_radius_m", "robot_radius", U::kMetre, 1e-3, 0.5, kPositive),
    Real<&P::impact_range_m>("impact_range_m", "impact_range", U::kMetre, 0.0, 5.0, kPositive),
    Real<&P::memory_time_s>("memory_time_s", "memory_time", U::kSecond, 0.0, 1e5,
                            {0.0, true, 1e7, false, "must be > 0 and finite", "must be <= 1e7 s"}),
    Enum<&P::repel_method>("repel_method", "repel", wire::kRepelMethodNames),
    Real<&P::turn_back_jitter_rad>("turn_back_jitter_rad", "turn_back_jitter", U::kRadian, 0.0, kPi,
                                   Within(0.0, false, kPi, false, "must be in [0, pi]")),
    Real<&P::random_range_width_rad>("random_range_width_rad", "random_range_width", U::kRadian, 0.0, 2.0 * kPi,
                                     Within(0.0, false, 2.0 * kPi, false, "must be in [0, 2 pi]")),
    Real<&P::braitenberg_gain>("braitenberg_gain", "braitenberg_gain", U::kNone, 0.0, 1.0, kNonNegative),
    Bool<&P::banned_repel_boundary>("banned_repel_boundary"),
    Enum<&P::collision_offset>("collision_offset", "collision_offset", wire::kCollisionOffsetNames),
    Enum<&P::odometry>("odometry", "odometry", wire::kOdometryModeNames),
    Real<&P::wheel_radius_m>("wheel_radius_m", "wheel_radius", U::kMetre, 1e-3, 0.5, kPositive),
    Real<&P::axle_m>("axle_m", "axle", U::kMetre, 1e-3, 1.0, kPositive),
    Integer<&P::steps_per_rev>("steps_per_rev", 1, 1000000, AtLeast(1, "must be >= 1")),
    Enum<&P::debounce_mode>("debounce_mode", "debounce", wire::kDebounceModeNames),
    Bool<&P::camera_none_robot>("camera_none_robot"),
    Enum<&P::banned_turn>("banned_turn", "banned_turn", wire::kBannedTurnNames),
    Real<&P::boundary_distance_m>("boundary_distance_m", "boundary_distance", U::kMetre, 0.0, 5.0, kNonNegative),
    Real<&P::repel_distance_m>("repel_distance_m", "repel_distance", U::kMetre, 0.0, 5.0, kNonNegative),
    Enum<&P::dead_end_escape>("dead_end_escape", "dead_end_escape", wire::kDeadEndEscapeNames),
    Integer<&P::escape_repels>("escape_repels", 2, 100, AtLeast(2, "must be >= 2")),
    Real<&P::escape_window_s>("escape_window_s", "escape_window", U::kSecond, 0.01, 1e4, kPositive),
    Real<&P::escape_radius_m>("escape_radius_m", "escape_radius", U::kMetre, 0.0, 5.0, kNonNegative),
    Real<&P::escape_step_m>("escape_step_m", "escape_step", U::kMetre, 1e-3, 10.0, kPositive),
    Bool<&P::heading_side_repel>("heading_side_repel"),
};

}  // namespace

std::span<const ParamField> ControllerParamFields() { return kFields; }

}  // namespace swarm::controller
