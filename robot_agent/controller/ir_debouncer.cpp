#include "robot_agent/controller/ir_debouncer.h"

namespace swarm::controller {

std::optional<int> WinningSensor(const std::array<uint16_t, 8>& ir, uint16_t threshold) {
  int best = -1;
  for (int i = 0; i < 8; ++i) {
    if (i == kBackSensorA || i == kBackSensorB) continue;
    if (ir[i] < threshold) continue;
    if (best < 0 || ir[i] > ir[best]) best = i;
  }
  if (best < 0) return std::nullopt;
  return best;
}

std::optional<int> IrDebouncer::Update(const std::array<uint16_t, 8>& ir) {
  const std::optional<int> winner = WinningSensor(ir, threshold_);
  if (!winner) {
    Reset();
    return std::nullopt;
  }
  if (*winner != candidate_) {
    candidate_ = *winner;
    count_ = 0;
  }
  ++count_;
  if (count_ >= debounce_ticks_) {
    const int confirmed = candidate_;
    Reset();
    return confirmed;
  }
  return std::nullopt;
}

}  // namespace swarm::controller
