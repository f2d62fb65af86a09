#include "vicon_bridge/udp_receiver.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "common/clock.h"

namespace swarm::vicon {
namespace {

std::runtime_error SystemError(const std::string& what) {
  return std::runtime_error(what + ": " + std::strerror(errno));
}

}  // namespace

void UdpReceiverOptions::Validate() const {
  if (port < 0 || port > 65535) throw std::invalid_argument("--port: must be 0..65535, got " + std::to_string(port));
  in_addr addr{};
  if (inet_pton(AF_INET, bind_address.c_str(), &addr) != 1) {
    throw std::invalid_argument("--bind: not an IPv4 address: '" + bind_address + "'");
  }
}

UdpReceiver::UdpReceiver(const UdpReceiverOptions& options) {
  options.Validate();
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw SystemError("socket");
  const int one = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &one, sizeof one);
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &options.receive_buffer_bytes, sizeof options.receive_buffer_bytes);

  in_addr addr{};
  inet_pton(AF_INET, options.bind_address.c_str(), &addr);
  const bool multicast = IN_MULTICAST(ntohl(addr.s_addr));
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_port = htons(static_cast<uint16_t>(options.port));
  local.sin_addr.s_addr = multicast ? htonl(INADDR_ANY) : addr.s_addr;
  if (multicast) ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&local), sizeof local) != 0) {
    const auto error = SystemError("bind " + options.bind_address + ":" + std::to_string(options.port));
    ::close(fd_);
    throw error;
  }
  if (multicast) {
    ip_mreq group{};
    group.imr_multiaddr = addr;
    group.imr_interface.s_addr = htonl(INADDR_ANY);
    if (::setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &group, sizeof group) != 0) {
      const auto error = SystemError("join multicast group " + options.bind_address);
      ::close(fd_);
      throw error;
    }
  }
  sockaddr_in bound{};
  socklen_t length = sizeof bound;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &length);
  port_ = ntohs(bound.sin_port);
}

UdpReceiver::~UdpReceiver() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpReceiver::Receive(std::vector<uint8_t>& datagram, int64_t& recv_ns, int timeout_ms) {
  pollfd pfd{fd_, POLLIN, 0};
  const int ready = ::poll(&pfd, 1, timeout_ms);
  if (ready <= 0) return false;  // timeout or EINTR (a signal asked us to stop)

  datagram.resize(kMaxDatagramBytes);
  iovec iov{datagram.data(), datagram.size()};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  const ssize_t n = ::recvmsg(fd_, &msg, MSG_DONTWAIT);
  if (n < 0) {
    datagram.clear();
    return false;
  }
  datagram.resize(static_cast<size_t>(n));
  recv_ns = 0;
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
      timespec ts{};
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      recv_ns = common::ToNs(ts);
    }
  }
  if (recv_ns == 0) recv_ns = common::RealtimeNowNs();
  return true;
}

}  // namespace swarm::vicon
