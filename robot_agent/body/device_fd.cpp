#include "robot_agent/body/device_fd.h"

#include <fcntl.h>
#include <unistd.h>

namespace swarm::body {

DeviceFd::~DeviceFd() {
  if (fd_ >= 0) ::close(fd_);
}

bool DeviceFd::Open(const std::string& path) {
  fd_ = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  return fd_ >= 0;
}

}  // namespace swarm::body
