// FakeEpuck2: a test double playing the e-puck2's main processor on the
// Pi-puck's I2C bus. It decodes the actuator packet with the real codec
// (a packet with a wrong checksum is ignored, as the firmware does: the
// wheels keep their last speeds), integrates the step counters from the
// speeds over `seconds_per_transfer` per transaction (16-bit, wrapping), and
// answers a sensor packet built with the real codec from scripted proximity
// values. Injected faults, each for the next `count` transactions:
//   kWrongChecksum  the reply's checksum byte is off by one
//   kShortRead      the slave stops driving after `short_read_bytes`: the
//                   rest reads 0xFF (the bus's pull-ups)
//   kBusError       the transaction fails (I2cError, "Remote I/O error")
//   kStall          the slave stretches the clock: the call blocks for
//                   `stall_ms`, then fails as the adapter times out
#pragma once

#include <array>
#include <cstdint>
#include <mutex>

#include "robot_agent/body/i2c_device.h"

namespace swarm::body::i2c {

enum class I2cFault { kWrongChecksum, kShortRead, kBusError, kStall };

struct FakeEpuck2Options {
  double seconds_per_transfer = 0.05;  // 20 Hz
  int stall_ms = 30;
  int short_read_bytes = 20;
};

class FakeEpuck2 final : public I2cDevice {
 public:
  explicit FakeEpuck2(FakeEpuck2Options options = {}) : options_(options) {}
  void Transfer(const ActuatorPacket& tx, SensorPacket& rx) override;
  std::string name() const override { return "fake-epuck2@0x1f"; }

  void Inject(I2cFault fault, int count = 1);
  void SetProximity(const std::array<uint16_t, 8>& proximity);
  void SetSteps(int32_t left, int32_t right);

  // What the fake has seen, read under one lock (one consistent moment).
  struct Snapshot {
    // The last actuator packet with a good checksum.
    Actuators last_command;
    // Transactions attempted, the failed ones included.
    int transfers = 0;
    // Actuator packets ignored for their checksum.
    int bad_commands = 0;
    // The wheels' step counters, left and right, in whole steps (not wrapped).
    std::array<int32_t, 2> steps{0, 0};
  };
  Snapshot snapshot() const;

 private:
  FakeEpuck2Options options_;
  mutable std::mutex mutex_;
  Actuators command_;
  std::array<uint16_t, 8> proximity_{};
  std::array<double, 2> steps_{0, 0};
  int transfers_ = 0;
  int bad_commands_ = 0;
  I2cFault fault_ = I2cFault::kBusError;
  int fault_count_ = 0;
};

}  // namespace swarm::body::i2c
