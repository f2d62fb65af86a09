#include "robot_agent/body/spi_spidev.h"

#include <linux/spi/spidev.h>
#include <sys/ioctl.h>

#include <bit>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace swarm::body::spi {

// spidev moves 16-bit words as host-order u16; the codec writes them low byte
// first. Both agree only on little-endian hosts (every ARM Linux board and x86
// this runs on); a big-endian port must swap bytes here.
static_assert(std::endian::native == std::endian::little, "spi_spidev.cpp assumes a little-endian host");

void Validate(const SpidevOptions& options) {
  if (options.path.empty()) throw std::invalid_argument("spi.device: empty path");
  if (options.mode > 3) {
    throw std::invalid_argument("spi.mode = " + std::to_string(options.mode) + ": must be 0..3");
  }
  if (options.bits_per_word != 8 && options.bits_per_word != 16) {
    throw std::invalid_argument("spi.bits_per_word = " + std::to_string(options.bits_per_word) + ": must be 8 or 16");
  }
  if (options.speed_hz == 0) throw std::invalid_argument("spi.speed_hz = 0: must be > 0");
}

namespace {
std::string Errno(const std::string& what, const std::string& path) {
  return path + ": " + what + ": " + std::strerror(errno);
}
}  // namespace

SpidevDevice::SpidevDevice(const SpidevOptions& options) : options_(options) {
  Validate(options_);
  if (!fd_.Open(options_.path)) throw SpiError(Errno("cannot open", options_.path));
  // Errno() reads errno before fd_ closes on the way out.
  auto fail = [this](const std::string& what) { throw SpiError(Errno(what, options_.path)); };
  const int fd = fd_.get();
  uint8_t mode = options_.mode;
  if (::ioctl(fd, SPI_IOC_WR_MODE, &mode) < 0) fail("SPI_IOC_WR_MODE (is this a spidev device?)");
  uint8_t bits = options_.bits_per_word;
  if (::ioctl(fd, SPI_IOC_WR_BITS_PER_WORD, &bits) < 0) fail("SPI_IOC_WR_BITS_PER_WORD");
  uint32_t speed = options_.speed_hz;
  if (::ioctl(fd, SPI_IOC_WR_MAX_SPEED_HZ, &speed) < 0) fail("SPI_IOC_WR_MAX_SPEED_HZ");
  // Read back: a controller may silently refuse a setting.
  uint8_t mode_rd = 0xFF, bits_rd = 0;
  if (::ioctl(fd, SPI_IOC_RD_MODE, &mode_rd) < 0) fail("SPI_IOC_RD_MODE");
  if (::ioctl(fd, SPI_IOC_RD_BITS_PER_WORD, &bits_rd) < 0) fail("SPI_IOC_RD_BITS_PER_WORD");
  if (mode_rd != options_.mode || bits_rd != options_.bits_per_word) {
    errno = EINVAL;
    fail("controller reports mode " + std::to_string(mode_rd) + ", " + std::to_string(bits_rd) +
         " bits per word after setting mode " + std::to_string(options_.mode) + ", " +
         std::to_string(options_.bits_per_word));
  }
}

Frame SpidevDevice::Transfer(const Frame& tx) {
  Frame rx{};
  spi_ioc_transfer xfer;
  std::memset(&xfer, 0, sizeof xfer);
  xfer.tx_buf = reinterpret_cast<uintptr_t>(tx.data());
  xfer.rx_buf = reinterpret_cast<uintptr_t>(rx.data());
  xfer.len = static_cast<uint32_t>(tx.size());
  xfer.speed_hz = options_.speed_hz;
  xfer.bits_per_word = options_.bits_per_word;
  const int n = ::ioctl(fd_.get(), SPI_IOC_MESSAGE(1), &xfer);
  if (n < 0) throw SpiError(Errno("SPI_IOC_MESSAGE", options_.path));
  if (static_cast<std::size_t>(n) != tx.size()) {
    throw SpiError(options_.path + ": short SPI transfer: " + std::to_string(n) + " of " +
                   std::to_string(tx.size()) + " bytes");
  }
  return rx;
}

}  // namespace swarm::body::spi
