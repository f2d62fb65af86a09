#include "ground_station/dashboard/fsm_timeline.h"

#include <algorithm>
#include <map>

namespace swarm::dashboard {

void FsmTimeline::Add(int64_t t_ns, int state) {
  if (!segments_.empty() && t_ns < last_t_ns_) return;
  last_t_ns_ = t_ns;
  if (segments_.empty() || segments_.back().state != state) segments_.push_back({t_ns, state});
}

std::vector<int> FsmTimeline::Binned(int64_t t0_ns, int64_t t1_ns, int bins) const {
  std::vector<int> out(static_cast<size_t>(std::max(bins, 0)), -1);
  if (bins <= 0 || t1_ns <= t0_ns || segments_.empty()) return out;
  const double bin_ns = static_cast<double>(t1_ns - t0_ns) / bins;
  // Walk segments and bins together: O(segments + bins).
  std::vector<std::map<int, int64_t>> time_in(static_cast<size_t>(bins));
  for (size_t i = 0; i < segments_.size(); ++i) {
    const int64_t a = std::max(segments_[i].t_start_ns, t0_ns);
    const int64_t b = std::min(i + 1 < segments_.size() ? segments_[i + 1].t_start_ns : last_t_ns_, t1_ns);
    if (b < a) continue;
    int first = static_cast<int>((a - t0_ns) / bin_ns);
    int last = static_cast<int>((b - t0_ns) / bin_ns);
    first = std::clamp(first, 0, bins - 1);
    last = std::clamp(last, 0, bins - 1);
    for (int k = first; k <= last; ++k) {
      const int64_t lo = std::max(a, t0_ns + static_cast<int64_t>(k * bin_ns));
      const int64_t hi = std::min(b, t0_ns + static_cast<int64_t>((k + 1) * bin_ns));
      // +1 so that a zero-length (single-sample) segment still marks its bin.
      time_in[static_cast<size_t>(k)][segments_[i].state] += std::max<int64_t>(hi - lo, 0) + 1;
    }
  }
  for (int k = 0; k < bins; ++k) {
    int64_t best = 0;
    for (const auto& [state, ns] : time_in[static_cast<size_t>(k)]) {
      if (ns > best) {
        best = ns;
        out[static_cast<size_t>(k)] = state;
      }
    }
  }
  return out;
}

}  // namespace swarm::dashboard
