// BusError: any failure of one exchange between a robot's computer and its
// board (the ioctl failed, a short or corrupt reply, a board that does not
// answer). Each bus has its own (spi::SpiError, i2c::I2cError); a BoardBody
// (board_body.h) latches a fault on any of them.
#pragma once

#include <stdexcept>

namespace swarm::body {

class BusError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace swarm::body
