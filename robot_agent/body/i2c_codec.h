// The e-puck2's I2C packets as the Pi-puck exchanges them with the robot's
// main processor (I2C slave at address 0x1F, bus 12 on current Pi-puck
// images, bus 4 on older ones; docs/epuck.md): one transaction
// is a write of the actuator packet then a read of the sensor packet, at up
// to 20 Hz. Each packet ends with the XOR of its data bytes. Multi-byte
// fields are little-endian.
//
// Actuator packet (Pi -> robot), 19 data bytes + checksum:
//   0-1 left speed, int16 steps/s     2-3 right speed
//   4   sound id (0 none)             5   LED1/3/5/7 on (bits 0-3)
//   6-17 LED2/4/6/8 red, green, blue (0..100 each)
//   18  settings (bit 0 calibrate IR, bit 1 onboard obstacle avoidance,
//       bit 2 steps mode instead of speed)           19 checksum
// Sensor packet (robot -> Pi), 47 data bytes + checksum:
//   0-15 proximity[8] uint16          16-31 ambient[8] uint16
//   32-39 microphones[4] uint16       40 selector (bits 0-3), button (bit 4)
//   41-42 left step counter, int16 (wraps)            43-44 right
//   45  TV remote (RC5) byte          46 reserved       47 checksum
// Some firmware and libraries describe a 46-byte sensor packet (no
// reserved byte); docs/epuck.md's 47 is used here.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "robot_agent/body/bus_error.h"

namespace swarm::body::i2c {

constexpr uint8_t kRobotAddress = 0x1F;
constexpr std::size_t kActuatorDataBytes = 19;
constexpr std::size_t kSensorDataBytes = 47;
using ActuatorPacket = std::array<uint8_t, kActuatorDataBytes + 1>;
using SensorPacket = std::array<uint8_t, kSensorDataBytes + 1>;

namespace settings_bit {
constexpr uint8_t kCalibrateIr = 1u << 0;
constexpr uint8_t kObstacleAvoidance = 1u << 1;
constexpr uint8_t kStepsMode = 1u << 2;
}  // namespace settings_bit

// Any failure of one transaction: the ioctl failed (bus error, no
// acknowledge, adapter timeout), or the reply is not a valid packet.
class I2cError : public BusError {
 public:
  using BusError::BusError;
};

struct Actuators {
  int16_t left_steps_s = 0;
  int16_t right_steps_s = 0;
  uint8_t sound = 0;
  uint8_t red_leds = 0;                              // bits 0-3: LED1, LED3, LED5, LED7
  std::array<std::array<uint8_t, 3>, 4> rgb_leds{};  // LED2, LED4, LED6, LED8: r, g, b 0..100
  uint8_t settings = 0;
  bool operator==(const Actuators&) const = default;
};

struct Sensors {
  std::array<uint16_t, 8> proximity{};
  std::array<uint16_t, 8> ambient{};
  std::array<uint16_t, 4> microphones{};
  uint8_t selector = 0;  // 0..15
  bool button = false;
  int16_t left_steps = 0;
  int16_t right_steps = 0;
  uint8_t tv_remote = 0;
  bool operator==(const Sensors&) const = default;
};

uint8_t XorChecksum(const uint8_t* data, std::size_t n);

// Pi side. Speeds are clamped to +/- max_abs_steps_s; RGB values to 100.
ActuatorPacket EncodeActuators(const Actuators& a, int16_t max_abs_steps_s);
// Throws I2cError("sensor packet checksum ...") if the checksum is wrong.
Sensors DecodeSensors(const SensorPacket& packet);

// Robot side (the fake endpoint). DecodeActuators throws I2cError on a wrong checksum.
Actuators DecodeActuators(const ActuatorPacket& packet);
SensorPacket EncodeSensors(const Sensors& s);

}  // namespace swarm::body::i2c
