// A bound UDP socket that hands out datagrams with their host receive time.
//
// Receive time is the kernel's (SO_TIMESTAMPNS, CLOCK_REALTIME ns) so it does
// not include the bridge's own scheduling delay; if the kernel gives none,
// the time after recvmsg() returns is used. Binding to a multicast address
// joins that group on all interfaces (Tracker can send to one).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace swarm::vicon {

struct UdpReceiverOptions {
  std::string bind_address = "0.0.0.0";  // IPv4 address of a local interface, or a multicast group
  int port = 51001;                      // Tracker's default; 0 = any free port (tests)
  int receive_buffer_bytes = 4 << 20;    // SO_RCVBUF request (the kernel may cap it)
  void Validate() const;                 // throws std::invalid_argument naming the field
};

class UdpReceiver {
 public:
  static constexpr size_t kMaxDatagramBytes = 65536;

  // Throws std::runtime_error with the system's reason if the socket cannot be bound.
  explicit UdpReceiver(const UdpReceiverOptions& options);
  ~UdpReceiver();
  UdpReceiver(const UdpReceiver&) = delete;
  UdpReceiver& operator=(const UdpReceiver&) = delete;

  // Waits up to timeout_ms for one datagram. Returns false on timeout or
  // EINTR. `datagram` is resized to the received length.
  bool Receive(std::vector<uint8_t>& datagram, int64_t& recv_ns, int timeout_ms);

  int port() const { return port_; }  // the bound port (useful with port 0)

 private:
  int fd_ = -1;
  int port_ = 0;
};

}  // namespace swarm::vicon
