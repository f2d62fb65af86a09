// A test double that plays the dsPIC on the other end of the SPI bus, so the
// e-puck body can be driven without hardware through the real codec:
//  - it decodes each exchange exactly as the slave does, through the one-word
//    shift (Figure 2-7 indices, via spi::DspicReceiveBuffer), and records the
//    commands it read ("echo": tests read them back with commands());
//  - its wheel step counters integrate the commanded speeds over its tick
//    (int16, wrapping like the firmware's), so encoder odometry can be tested;
//  - it serves scripted sensor values (a queue; the last one repeats);
//  - it can fail the next N exchanges (SpiError) or answer with the bus
//    floating high (all 0xFFFF), to test the body's fault handling.
// The reply of an exchange carries the state from before that exchange's
// command, as on the real full-duplex bus.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "robot_agent/body/spi_device.h"

namespace swarm::body::spi {

class FakeDspic final : public SpiDevice {
 public:
  // tick_s: time one exchange stands for (the agent's 10 ms loop).
  explicit FakeDspic(double tick_s = 0.01) : tick_s_(tick_s) {}

  Frame Transfer(const Frame& tx) override;
  std::string name() const override { return "fake-dspic"; }

  // Sensor values to serve, one per exchange; the last one repeats. The
  // tacl/tacr fields of scripted frames are ignored: the counters come from
  // the integrated commands (unless SetStepCounters is used).
  void Script(std::vector<Sensors> frames);
  void SetStepCounters(int16_t left, int16_t right);
  // The next `count` transfers throw SpiError (and change no state).
  void FailNext(int count) { fail_next_ = count; }
  // The next `count` transfers reply all 0xFFFF (MISO floating high: dsPIC
  // off or unplugged) and change no state.
  void FloatNext(int count) { float_next_ = count; }

  // Every command the dsPIC read, in order (failed exchanges excluded).
  const std::vector<Command>& commands() const { return commands_; }
  const std::vector<std::array<uint16_t, kWords>>& receive_buffers() const { return receive_buffers_; }
  int transfers() const { return transfers_; }     // attempted, including failed ones
  int16_t left_speed() const { return left_steps_s_; }   // motor speeds in force
  int16_t right_speed() const { return right_steps_s_; }

 private:
  double tick_s_;
  std::deque<Sensors> script_;
  Sensors current_;
  int fail_next_ = 0;
  int float_next_ = 0;
  int transfers_ = 0;
  uint16_t last_word0_ = 0;
  int16_t left_steps_s_ = 0;
  int16_t right_steps_s_ = 0;
  double left_steps_ = 0.0;   // integrated, before wrapping to int16
  double right_steps_ = 0.0;
  std::vector<Command> commands_;
  std::vector<std::array<uint16_t, kWords>> receive_buffers_;
};

}  // namespace swarm::body::spi
