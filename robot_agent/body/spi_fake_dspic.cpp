#include "robot_agent/body/spi_fake_dspic.h"

#include <cmath>

namespace swarm::body::spi {

namespace {
int16_t Wrap16(double steps) {
  const int64_t n = static_cast<int64_t>(std::floor(steps));
  return static_cast<int16_t>(static_cast<uint16_t>(static_cast<uint64_t>(n) & 0xFFFFu));
}
}  // namespace

void FakeDspic::Script(std::vector<Sensors> frames) {
  script_.assign(frames.begin(), frames.end());
}

void FakeDspic::SetStepCounters(int16_t left, int16_t right) {
  left_steps_ = left;
  right_steps_ = right;
}

Frame FakeDspic::Transfer(const Frame& tx) {
  ++transfers_;
  if (fail_next_ > 0) {
    --fail_next_;
    throw SpiError("fake-dspic: injected transfer failure");
  }
  if (float_next_ > 0) {
    --float_next_;
    Frame high;
    high.fill(0xFF);
    return high;
  }
  // The reply was loaded into the slave's transmit buffer before this
  // exchange: sensors as they are now, step counters up to the last tick.
  if (!script_.empty()) {
    current_ = script_.front();
    if (script_.size() > 1) script_.pop_front();
  }
  Sensors reply = current_;
  reply.tacl = Wrap16(left_steps_);
  reply.tacr = Wrap16(right_steps_);
  const Frame out = DspicEncodeSensors(reply);

  // What the slave reads, with its one-word shift.
  const auto buffer = DspicReceiveBuffer(tx, last_word0_);
  last_word0_ = buffer[0];
  const Command command = DspicReadCommand(buffer);
  receive_buffers_.push_back(buffer);
  commands_.push_back(command);
  if (command.cmd & cmd_bit::kSetMotor) {
    left_steps_s_ = command.left_steps_s;
    right_steps_s_ = command.right_steps_s;
  }
  if (command.cmd & cmd_bit::kReset) {
    left_steps_s_ = right_steps_s_ = 0;
    left_steps_ = right_steps_ = 0.0;
  }
  // The motors run at the speeds in force until the next exchange.
  left_steps_ += left_steps_s_ * tick_s_;
  right_steps_ += right_steps_s_ * tick_s_;
  return out;
}

}  // namespace swarm::body::spi
