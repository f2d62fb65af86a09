#include "ground_station/sweep/summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace swarm::sweep {

namespace {

Quantile QuantileOf(const std::vector<double>& sorted, double p) {
  const double h = (static_cast<double>(sorted.size()) - 1.0) * p;
  const size_t lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double frac = h - static_cast<double>(lo);
  const bool uses_hi = frac > 0.0;
  if (std::isinf(sorted[lo]) || (uses_hi && std::isinf(sorted[hi]))) return {true, 0.0};
  return {false, sorted[lo] + (uses_hi ? frac * (sorted[hi] - sorted[lo]) : 0.0)};
}

}  // namespace

Summary Summarize(const std::vector<std::optional<double>>& values, bool censorable) {
  Summary s;
  std::vector<double> v;
  for (const auto& x : values) {
    if (x) {
      v.push_back(*x);
    } else if (censorable) {
      v.push_back(std::numeric_limits<double>::infinity());
      ++s.censored;
    } else {
      ++s.missing;
    }
  }
  s.n = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.q1 = QuantileOf(v, 0.25);
  s.median = QuantileOf(v, 0.5);
  s.q3 = QuantileOf(v, 0.75);
  return s;
}

std::string FormatQuantile(const std::optional<Quantile>& q, int digits, const std::string& cap_text, double scale) {
  if (!q) return "-";
  if (q->censored) return cap_text;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, q->value * scale);
  return buf;
}

std::string FormatSummary(const Summary& s, int digits, const std::string& cap_text, double scale) {
  if (!s.median) return "-";
  return FormatQuantile(s.median, digits, cap_text, scale) + " [" + FormatQuantile(s.q1, digits, cap_text, scale) +
         ", " + FormatQuantile(s.q3, digits, cap_text, scale) + "]";
}

}  // namespace swarm::sweep
