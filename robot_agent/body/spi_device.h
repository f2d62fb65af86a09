// A full-duplex SPI endpoint: what the e-puck body talks to. Implementations:
// SpidevDevice (spi_spidev.h, the Linux spidev ioctl on the extension board)
// and FakeDspic (spi_fake_dspic.h, a test double that plays the dsPIC).
#pragma once

#include <string>

#include "robot_agent/body/bus_error.h"
#include "robot_agent/body/spi_codec.h"

namespace swarm::body::spi {

// Any failure of one exchange (ioctl error, short transfer, device gone).
class SpiError : public BusError {
 public:
  using BusError::BusError;
};

class SpiDevice {
 public:
  virtual ~SpiDevice() = default;
  // Clocks out `tx` and returns the frame clocked in during the same exchange.
  // Throws SpiError on failure; then the contents of the reply are unknown.
  virtual Frame Transfer(const Frame& tx) = 0;
  // Human-readable endpoint, e.g. "/dev/spidev1.0".
  virtual std::string name() const = 0;
};

}  // namespace swarm::body::spi
