#include <linux/i2c-dev.h>
#include <linux/i2c.h>
#include <sys/ioctl.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "robot_agent/body/i2c_device.h"

namespace swarm::body::i2c {

void Validate(const I2cDevOptions& o) {
  if (o.path.empty()) throw std::invalid_argument("i2c.device: empty");
  if (o.address < 0x03 || o.address > 0x77) {
    throw std::invalid_argument("i2c.address = " + std::to_string(o.address) + ": must be a 7-bit address 3..119");
  }
  if (o.timeout_ms < 10 || o.timeout_ms > 1000) {
    throw std::invalid_argument("i2c.timeout_ms = " + std::to_string(o.timeout_ms) + ": must be in 10..1000");
  }
}

I2cDevDevice::I2cDevDevice(const I2cDevOptions& options) : options_(options) {
  Validate(options_);
  if (!fd_.Open(options_.path)) throw I2cError(options_.path + ": cannot open: " + std::strerror(errno));
  unsigned long funcs = 0;
  if (::ioctl(fd_.get(), I2C_FUNCS, &funcs) < 0 || !(funcs & I2C_FUNC_I2C)) {
    throw I2cError(options_.path + ": not an I2C adapter with combined transfers (I2C_FUNCS: " + std::strerror(errno) +
                   ")");
  }
  // I2C_TIMEOUT is in units of 10 ms.
  ::ioctl(fd_.get(), I2C_TIMEOUT, static_cast<unsigned long>((options_.timeout_ms + 9) / 10));
}

std::string I2cDevDevice::name() const {
  char buf[16];
  std::snprintf(buf, sizeof buf, "@0x%02x", options_.address);
  return options_.path + buf;
}

void I2cDevDevice::Transfer(const ActuatorPacket& tx, SensorPacket& rx) {
  i2c_msg msgs[2] = {};
  msgs[0].addr = static_cast<uint16_t>(options_.address);
  msgs[0].flags = 0;
  msgs[0].len = static_cast<uint16_t>(tx.size());
  msgs[0].buf = const_cast<uint8_t*>(tx.data());
  msgs[1].addr = static_cast<uint16_t>(options_.address);
  msgs[1].flags = I2C_M_RD;
  msgs[1].len = static_cast<uint16_t>(rx.size());
  msgs[1].buf = rx.data();
  i2c_rdwr_ioctl_data data{msgs, 2};
  int r;
  do {
    r = ::ioctl(fd_.get(), I2C_RDWR, &data);
  } while (r < 0 && errno == EINTR);
  if (r < 0) throw I2cError(name() + ": I2C_RDWR: " + std::strerror(errno));
  if (r != 2) throw I2cError(name() + ": short transfer: " + std::to_string(r) + " of 2 messages");
}

}  // namespace swarm::body::i2c
