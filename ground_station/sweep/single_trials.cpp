#include "ground_station/sweep/single_trials.h"

#include <algorithm>
#include <stdexcept>

#include "sim_agents/rng.h"

namespace swarm::sweep {

namespace {

// True when `v` orders every pair of groups as `ref` does; pairs `ref` ties are free.
bool SameOrder(const std::vector<double>& v, const std::vector<double>& ref) {
  for (size_t i = 0; i < ref.size(); ++i) {
    for (size_t j = i + 1; j < ref.size(); ++j) {
      if (ref[i] == ref[j]) continue;
      if ((ref[i] < ref[j]) != (v[i] < v[j]) || v[i] == v[j]) return false;
    }
  }
  return true;
}

}  // namespace

SingleTrialChances DrawSingleTrials(const std::vector<std::vector<double>>& groups, const SingleTrialOptions& options) {
  const size_t k = groups.size();
  for (const std::vector<double>& g : groups) {
    if (g.empty()) throw std::invalid_argument("DrawSingleTrials: a group has no trials");
  }
  const bool with_ref = !options.reference.empty();
  if (with_ref && options.reference.size() != k) {
    throw std::invalid_argument("DrawSingleTrials: " + std::to_string(options.reference.size()) +
                                " reference values for " + std::to_string(k) + " groups");
  }
  SingleTrialChances out;
  out.draws = options.draws;
  out.largest_share.assign(k, 0.0);
  for (const std::vector<double>& g : groups) {
    out.min.push_back(*std::min_element(g.begin(), g.end()));
    out.max.push_back(*std::max_element(g.begin(), g.end()));
  }
  double ref_range = 0.0;
  if (with_ref) {
    const auto [lo, hi] = std::minmax_element(options.reference.begin(), options.reference.end());
    ref_range = *hi - *lo;
    out.reference_largest = static_cast<size_t>(hi - options.reference.begin());
  }

  sim::Rng rng(options.seed);
  std::vector<double> v(k);
  size_t wide = 0, same = 0;
  for (size_t d = 0; d < options.draws; ++d) {
    for (size_t i = 0; i < k; ++i) {
      const size_t pick = std::min(groups[i].size() - 1, static_cast<size_t>(rng.Uniform() * groups[i].size()));
      v[i] = groups[i][pick];
    }
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    const double top = *hi;
    const auto ties = static_cast<double>(std::count(v.begin(), v.end(), top));
    for (size_t i = 0; i < k; ++i) {
      if (v[i] == top) out.largest_share[i] += 1.0 / ties;
    }
    if (with_ref) {
      wide += (top - *lo >= ref_range) ? 1 : 0;
      same += SameOrder(v, options.reference) ? 1 : 0;
    }
  }
  const double n = options.draws > 0 ? static_cast<double>(options.draws) : 1.0;
  for (double& s : out.largest_share) s /= n;
  if (with_ref) {
    out.range_at_least_reference = static_cast<double>(wide) / n;
    out.same_order_as_reference = static_cast<double>(same) / n;
  }
  return out;
}

}  // namespace swarm::sweep
