// SpiDevice over the Linux spidev driver (/dev/spidevB.C): the real link from
// the e-puck Linux extension board to the dsPIC. One exchange is one
// SPI_IOC_MESSAGE(1) ioctl with equal tx and rx buffers (full duplex).
#pragma once

#include <cstdint>
#include <string>

#include "robot_agent/body/device_fd.h"
#include "robot_agent/body/spi_device.h"

namespace swarm::body::spi {

struct SpidevOptions {
  std::string path = "/dev/spidev1.0";  // the extension board's bus 1, chip select 0
  uint8_t mode = 1;                     // SPI mode 1: CPOL 0, CPHA 1 (dsPIC slave)
  uint8_t bits_per_word = 16;           // the dsPIC's SPI runs in 16-bit mode
  uint32_t speed_hz = 20'000'000;       // clock of Liu & Winfield's driver; lower it on noisy boards
};

// Throws std::invalid_argument naming the field (mode not 0-3, bits not 8/16,
// speed 0, empty path).
void Validate(const SpidevOptions& options);

class SpidevDevice final : public SpiDevice {
 public:
  // Opens and configures the device (mode, word size, clock) and reads the
  // settings back. Throws SpiError naming the path and the failing step.
  explicit SpidevDevice(const SpidevOptions& options);

  Frame Transfer(const Frame& tx) override;
  std::string name() const override { return options_.path; }

 private:
  SpidevOptions options_;
  DeviceFd fd_;
};

}  // namespace swarm::body::spi
