// The range checks of the analysis options' Validate(): each throws
// std::invalid_argument "<key> must be > 0" (or ">= 0") naming the option
// by its key, e.g. "coverage.cell_m". NaN and infinities are out of range.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace swarm::analysis {

inline void RequirePositive(double v, const std::string& key) {
  if (!(v > 0.0) || !std::isfinite(v)) throw std::invalid_argument(key + " must be > 0");
}

inline void RequireNonNegative(double v, const std::string& key) {
  if (!(v >= 0.0) || !std::isfinite(v)) throw std::invalid_argument(key + " must be >= 0");
}

}  // namespace swarm::analysis
