#include "robot_agent/body/spi_codec.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace swarm::body::spi {

uint16_t WordAt(const Frame& frame, std::size_t word_index) {
  return static_cast<uint16_t>(frame.at(2 * word_index) | (frame.at(2 * word_index + 1) << 8));
}

void SetWord(Frame& frame, std::size_t word_index, uint16_t value) {
  frame.at(2 * word_index) = static_cast<uint8_t>(value & 0xFF);
  frame.at(2 * word_index + 1) = static_cast<uint8_t>(value >> 8);
}

int16_t ClampSteps(double steps_s, int16_t max_steps_s) {
  if (max_steps_s <= 0) {
    throw std::invalid_argument("max_steps_s = " + std::to_string(max_steps_s) + ": must be > 0");
  }
  if (std::isnan(steps_s)) return 0;  // a NaN command must never move a wheel
  const double limit = max_steps_s;
  if (steps_s > limit) return max_steps_s;
  if (steps_s < -limit) return static_cast<int16_t>(-max_steps_s);
  return static_cast<int16_t>(std::lround(steps_s));
}

Frame EncodeCommand(const Command& command, int16_t max_steps_s) {
  Frame frame{};  // reserved words and the dummy stay zero
  SetWord(frame, tx::kCmd, command.cmd);
  SetWord(frame, tx::kLeftMotor, static_cast<uint16_t>(ClampSteps(command.left_steps_s, max_steps_s)));
  SetWord(frame, tx::kRightMotor, static_cast<uint16_t>(ClampSteps(command.right_steps_s, max_steps_s)));
  SetWord(frame, tx::kLedCmd, command.leds);
  SetWord(frame, tx::kLedCycle, static_cast<uint16_t>(command.led_cycle));
  return frame;
}

namespace {
int16_t SignedWord(const Frame& frame, std::size_t index) { return static_cast<int16_t>(WordAt(frame, index)); }
}  // namespace

Sensors DecodeSensors(const Frame& received) {
  Sensors s;
  for (std::size_t i = 0; i < s.ir.size(); ++i) s.ir[i] = SignedWord(received, rx::kIr + i);
  for (std::size_t i = 0; i < s.acc.size(); ++i) s.acc[i] = SignedWord(received, rx::kAcc + i);
  for (std::size_t i = 0; i < s.mic.size(); ++i) s.mic[i] = SignedWord(received, rx::kMic + i);
  for (std::size_t i = 0; i < s.amb.size(); ++i) s.amb[i] = SignedWord(received, rx::kAmb + i);
  s.tacl = SignedWord(received, rx::kTacl);
  s.tacr = SignedWord(received, rx::kTacr);
  s.batt = SignedWord(received, rx::kBatt);
  return s;
}

std::array<uint16_t, kWords> DspicReceiveBuffer(const Frame& wire, uint16_t previous_word0) {
  std::array<uint16_t, kWords> buffer{};
  buffer[0] = previous_word0;
  for (std::size_t k = 0; k + 1 < kWords; ++k) buffer[k + 1] = WordAt(wire, k);
  return buffer;
}

Command DspicReadCommand(const std::array<uint16_t, kWords>& dspic_rx) {
  // Figure 2-7: dummy, cmd, left_motor, right_motor, led_cmd, led_cycle, reserved[19].
  Command c;
  c.cmd = dspic_rx[1];
  c.left_steps_s = static_cast<int16_t>(dspic_rx[2]);
  c.right_steps_s = static_cast<int16_t>(dspic_rx[3]);
  c.leds = dspic_rx[4];
  c.led_cycle = static_cast<int16_t>(dspic_rx[5]);
  return c;
}

Frame DspicEncodeSensors(const Sensors& sensors) {
  Frame frame{};
  auto put = [&frame](std::size_t index, int16_t value) { SetWord(frame, index, static_cast<uint16_t>(value)); };
  for (std::size_t i = 0; i < sensors.ir.size(); ++i) put(rx::kIr + i, sensors.ir[i]);
  for (std::size_t i = 0; i < sensors.acc.size(); ++i) put(rx::kAcc + i, sensors.acc[i]);
  for (std::size_t i = 0; i < sensors.mic.size(); ++i) put(rx::kMic + i, sensors.mic[i]);
  for (std::size_t i = 0; i < sensors.amb.size(); ++i) put(rx::kAmb + i, sensors.amb[i]);
  put(rx::kTacl, sensors.tacl);
  put(rx::kTacr, sensors.tacr);
  put(rx::kBatt, sensors.batt);
  return frame;
}

}  // namespace swarm::body::spi
