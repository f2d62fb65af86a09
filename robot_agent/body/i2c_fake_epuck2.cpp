#include "robot_agent/body/i2c_fake_epuck2.h"

#include <chrono>
#include <cmath>
#include <thread>

namespace swarm::body::i2c {

void FakeEpuck2::Transfer(const ActuatorPacket& tx, SensorPacket& rx) {
  I2cFault fault{};
  bool faulty = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++transfers_;
    if (fault_count_ > 0) {
      --fault_count_;
      fault = fault_;
      faulty = true;
    }
  }
  if (faulty && fault == I2cFault::kBusError) throw I2cError(name() + ": I2C_RDWR: Remote I/O error");
  if (faulty && fault == I2cFault::kStall) {
    std::this_thread::sleep_for(std::chrono::milliseconds(options_.stall_ms));
    throw I2cError(name() + ": I2C_RDWR: Connection timed out");
  }
  std::lock_guard<std::mutex> lock(mutex_);
  try {
    command_ = DecodeActuators(tx);
  } catch (const I2cError&) {
    ++bad_commands_;  // the firmware drops the packet; the wheels keep going
  }
  steps_[0] += command_.left_steps_s * options_.seconds_per_transfer;
  steps_[1] += command_.right_steps_s * options_.seconds_per_transfer;
  Sensors s;
  s.proximity = proximity_;
  // The robot's counters are int16 and wrap.
  s.left_steps = static_cast<int16_t>(static_cast<uint16_t>(static_cast<int32_t>(std::lround(steps_[0])) & 0xFFFF));
  s.right_steps = static_cast<int16_t>(static_cast<uint16_t>(static_cast<int32_t>(std::lround(steps_[1])) & 0xFFFF));
  rx = EncodeSensors(s);
  if (!faulty) return;
  if (fault == I2cFault::kWrongChecksum) rx[kSensorDataBytes] = static_cast<uint8_t>(rx[kSensorDataBytes] + 1);
  if (fault == I2cFault::kShortRead) {
    for (std::size_t i = static_cast<std::size_t>(options_.short_read_bytes); i < rx.size(); ++i) rx[i] = 0xFF;
  }
}

void FakeEpuck2::Inject(I2cFault fault, int count) {
  std::lock_guard<std::mutex> lock(mutex_);
  fault_ = fault;
  fault_count_ = count;
}

void FakeEpuck2::SetProximity(const std::array<uint16_t, 8>& proximity) {
  std::lock_guard<std::mutex> lock(mutex_);
  proximity_ = proximity;
}

void FakeEpuck2::SetSteps(int32_t left, int32_t right) {
  std::lock_guard<std::mutex> lock(mutex_);
  steps_ = {static_cast<double>(left), static_cast<double>(right)};
}

FakeEpuck2::Snapshot FakeEpuck2::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {command_, transfers_, bad_commands_,
          {static_cast<int32_t>(std::lround(steps_[0])), static_cast<int32_t>(std::lround(steps_[1]))}};
}

}  // namespace swarm::body::i2c
