#include "robot_agent/agent/virtual_ir_mixer.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace swarm::agent {

IrReadings CombineIr(const IrReadings& hardware, const IrReadings& virtual_ir, uint16_t virtual_floor) {
  IrReadings out{};
  for (std::size_t i = 0; i < out.size(); ++i) {
    const int reflected = std::max(0, int{virtual_ir[i]} - int{virtual_floor});
    out[i] = static_cast<uint16_t>(std::min(int{kIrSaturation}, int{hardware[i]} + reflected));
  }
  return out;
}

VirtualIrMixer::VirtualIrMixer(std::string robot_id, const VirtualIrOptions& options)
    : robot_id_(std::move(robot_id)), options_(options) {
  if (options_.max_age_ns <= 0) {
    throw std::invalid_argument("VirtualIrOptions.max_age_ns = " + std::to_string(options_.max_age_ns) +
                                ": must be > 0");
  }
}

bool VirtualIrMixer::Update(const wire::VirtualProximity& sample, int64_t receive_ns) {
  if (sample.robot_id != robot_id_) return false;  // another robot's virtual IR
  std::lock_guard<std::mutex> lock(mutex_);
  latest_ = sample.ir;
  latest_receive_ns_ = receive_ns;
  return true;
}

IrReadings VirtualIrMixer::Apply(const IrReadings& hardware, int64_t now_ns) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!latest_ || now_ns - latest_receive_ns_ > options_.max_age_ns) return hardware;
  return CombineIr(hardware, *latest_, options_.virtual_floor);
}

}  // namespace swarm::agent
