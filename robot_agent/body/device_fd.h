// DeviceFd: an open device file (/dev/spidevB.C, /dev/i2c-N) that closes
// itself, so a device class that fails half-way through its constructor, or
// goes, closes it on every path. Neither copyable nor movable: one owner.
#pragma once

#include <string>

namespace swarm::body {

class DeviceFd {
 public:
  DeviceFd() = default;  // nothing open
  ~DeviceFd();
  DeviceFd(const DeviceFd&) = delete;
  DeviceFd& operator=(const DeviceFd&) = delete;

  // open(path, O_RDWR | O_CLOEXEC), once; false if it failed (errno says why).
  bool Open(const std::string& path);
  int get() const { return fd_; }  // -1 while nothing is open

 private:
  int fd_ = -1;
};

}  // namespace swarm::body
