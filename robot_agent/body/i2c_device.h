// The e-puck2's I2C endpoint as the Pi-puck body talks to it: one combined
// transaction (write the actuator packet, then read the sensor packet, with a
// repeated start). Implementations: I2cDevDevice (/dev/i2c-N, the I2C_RDWR
// ioctl) and FakeEpuck2 (i2c_fake_epuck2.h, a test double).
#pragma once

#include <string>

#include "robot_agent/body/device_fd.h"
#include "robot_agent/body/i2c_codec.h"

namespace swarm::body::i2c {

class I2cDevice {
 public:
  virtual ~I2cDevice() = default;
  // Writes `tx` and reads the reply into `rx`. Throws I2cError if the bus
  // transaction fails; `rx` is then unspecified.
  virtual void Transfer(const ActuatorPacket& tx, SensorPacket& rx) = 0;
  virtual std::string name() const = 0;  // e.g. "/dev/i2c-12@0x1f"
};

struct I2cDevOptions {
  std::string path = "/dev/i2c-12";  // bus 4 on older Pi-puck images
  int address = kRobotAddress;
  int timeout_ms = 20;               // the adapter gives up on a stalled slave after this (10 ms units)
  bool operator==(const I2cDevOptions&) const = default;
};

// Throws std::invalid_argument naming the field.
void Validate(const I2cDevOptions& options);

class I2cDevDevice final : public I2cDevice {
 public:
  // Opens the bus and sets the adapter timeout. Throws I2cError naming the
  // path on failure (missing device, not an I2C adapter).
  explicit I2cDevDevice(const I2cDevOptions& options);
  void Transfer(const ActuatorPacket& tx, SensorPacket& rx) override;
  std::string name() const override;

 private:
  I2cDevOptions options_;
  DeviceFd fd_;
};

}  // namespace swarm::body::i2c
