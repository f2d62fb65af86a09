// vlab_switch: the virtual lab's userspace Ethernet switch. One TAP device per
// host, one thread: poll() on every TAP and the control FIFO, route each frame
// through the LinkModel (loss, delay, jitter, multicast on/off, link up/down)
// and hold it in a priority queue until its due time. It forwards only between
// its own TAP devices, so nothing it carries can leave the lab.
//
//   vlab_switch --control FIFO [--seed N] [--max-runtime-s S] [--multicast on|off]
//               HOST=TAPNAME...
//
// Control lines (one per write to the FIFO):
//   set HOST loss=0.2 delay_ms=50 jitter_ms=10 up=0|1    (any subset)
//   multicast on|off
//   stats                                                (counters to stderr)
// Prints "ready" on stdout once every TAP is open. Exits on SIGTERM/SIGINT or
// after --max-runtime-s (default 900), printing per-host counters to stderr.
#include <fcntl.h>
#include <linux/if.h>
#include <linux/if_tun.h>
#include <poll.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <queue>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/clock.h"
#include "tools/vlab/link_model.h"

namespace swarm::vlab {
namespace {

volatile sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

int OpenTap(const std::string& name) {
  const int fd = open("/dev/net/tun", O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("open /dev/net/tun: " + std::string(strerror(errno)));
  ifreq ifr{};
  ifr.ifr_flags = IFF_TAP | IFF_NO_PI;
  if (name.size() >= IFNAMSIZ) throw std::runtime_error("TAP name too long: " + name);
  std::memcpy(ifr.ifr_name, name.c_str(), name.size());
  if (ioctl(fd, TUNSETIFF, &ifr) < 0) {
    close(fd);
    throw std::runtime_error("TUNSETIFF " + name + ": " + strerror(errno));
  }
  return fd;
}

struct Port {
  std::string host;
  int fd = -1;
  uint64_t rx = 0, tx = 0, tx_errors = 0;
};

struct Pending {
  int64_t due_ns;
  uint64_t order;  // FIFO among equal due times
  size_t port;
  std::vector<uint8_t> frame;
  bool operator>(const Pending& o) const { return due_ns != o.due_ns ? due_ns > o.due_ns : order > o.order; }
};

struct Options {
  std::string control;
  uint64_t seed = 1;
  double max_runtime_s = 900;
  bool multicast = true;
  std::vector<std::pair<std::string, std::string>> ports;  // host, tap
};

Options ParseArgs(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--control") {
      o.control = next();
    } else if (a == "--seed") {
      o.seed = std::stoull(next());
    } else if (a == "--max-runtime-s") {
      o.max_runtime_s = std::stod(next());
    } else if (a == "--multicast") {
      const std::string v = next();
      if (v != "on" && v != "off") throw std::invalid_argument("--multicast " + v + ": on or off");
      o.multicast = v == "on";
    } else if (a.find('=') != std::string::npos && a[0] != '-') {
      o.ports.emplace_back(a.substr(0, a.find('=')), a.substr(a.find('=') + 1));
    } else {
      throw std::invalid_argument("unknown argument '" + a + "'");
    }
  }
  if (o.control.empty()) throw std::invalid_argument("--control FIFO is required");
  if (o.ports.size() < 2) throw std::invalid_argument("at least two HOST=TAP ports are required");
  if (!(o.max_runtime_s > 0)) throw std::invalid_argument("--max-runtime-s must be > 0");
  return o;
}

class Switch {
 public:
  explicit Switch(const Options& o) : model_(o.ports.size(), o.seed), max_runtime_s_(o.max_runtime_s) {
    model_.SetMulticast(o.multicast);
    for (const auto& [host, tap] : o.ports) ports_.push_back({host, OpenTap(tap)});
    control_fd_ = open(o.control.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);  // RDWR: never sees EOF
    if (control_fd_ < 0) throw std::runtime_error("open " + o.control + ": " + strerror(errno));
  }
  ~Switch() {
    for (const Port& p : ports_) close(p.fd);
    close(control_fd_);
  }

  void Run() {
    std::printf("ready\n");
    std::fflush(stdout);
    const int64_t end_ns = common::MonotonicNowNs() + static_cast<int64_t>(max_runtime_s_ * 1e9);
    std::vector<pollfd> fds;
    for (const Port& p : ports_) fds.push_back({p.fd, POLLIN, 0});
    fds.push_back({control_fd_, POLLIN, 0});
    std::vector<uint8_t> buf(65536);
    while (!g_stop) {
      int64_t now = common::MonotonicNowNs();
      if (now >= end_ns) {
        std::fprintf(stderr, "vlab_switch: --max-runtime-s %.0f reached, exiting\n", max_runtime_s_);
        break;
      }
      Deliver(now);
      now = common::MonotonicNowNs();
      int64_t wait_ns = 100'000'000;
      if (!queue_.empty()) wait_ns = std::clamp<int64_t>(queue_.top().due_ns - now, 0, wait_ns);
      const timespec timeout{static_cast<time_t>(wait_ns / 1'000'000'000), static_cast<long>(wait_ns % 1'000'000'000)};
      if (ppoll(fds.data(), fds.size(), &timeout, nullptr) < 0 && errno != EINTR) throw std::runtime_error("poll failed");
      now = common::MonotonicNowNs();
      for (size_t i = 0; i < ports_.size(); ++i) {
        if (!(fds[i].revents & POLLIN)) continue;
        for (int burst = 0; burst < 64; ++burst) {
          const ssize_t n = read(ports_[i].fd, buf.data(), buf.size());
          if (n <= 0) break;
          ++ports_[i].rx;
          Enqueue(i, buf.data(), static_cast<size_t>(n), now);
        }
      }
      if (fds.back().revents & POLLIN) ReadControl();
    }
    PrintStats();
  }

 private:
  void Enqueue(size_t src, const uint8_t* frame, size_t n, int64_t now) {
    for (const Delivery& d : model_.Route(src, frame, n, now)) {
      if (queued_bytes_ + n > kMaxQueuedBytes) {
        ++overflow_;
        continue;
      }
      queued_bytes_ += n;
      queue_.push({d.due_ns, order_++, d.port, std::vector<uint8_t>(frame, frame + n)});
    }
  }

  void Deliver(int64_t now) {
    while (!queue_.empty() && queue_.top().due_ns <= now) {
      const Pending& p = queue_.top();
      Port& port = ports_[p.port];
      if (write(port.fd, p.frame.data(), p.frame.size()) == static_cast<ssize_t>(p.frame.size())) {
        ++port.tx;
        const int64_t late_ns = now - p.due_ns;
        late_sum_ns_ += late_ns;
        late_max_ns_ = std::max(late_max_ns_, late_ns);
      } else {
        ++port.tx_errors;  // interface down inside its namespace, or its queue full
      }
      queued_bytes_ -= p.frame.size();
      queue_.pop();
    }
  }

  void ReadControl() {
    char chunk[4096];
    ssize_t n;
    while ((n = read(control_fd_, chunk, sizeof chunk)) > 0) control_buf_.append(chunk, static_cast<size_t>(n));
    size_t nl;
    while ((nl = control_buf_.find('\n')) != std::string::npos) {
      const std::string line = control_buf_.substr(0, nl);
      control_buf_.erase(0, nl + 1);
      try {
        Command(line);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "vlab_switch: control '%s': %s\n", line.c_str(), e.what());
      }
    }
  }

  void Command(const std::string& line) {
    std::istringstream in(line);
    std::string verb;
    in >> verb;
    if (verb == "set") {
      std::string host, rest;
      in >> host;
      std::getline(in, rest);
      const size_t i = PortOf(host);
      LinkParams p = model_.Get(i);
      ParseLinkParams(rest, p);
      model_.Set(i, p);
      std::fprintf(stderr, "vlab_switch: %s loss=%.3f delay_ms=%.1f jitter_ms=%.1f up=%d\n", host.c_str(), p.loss,
                   p.delay_ns * 1e-6, p.jitter_ns * 1e-6, p.up ? 1 : 0);
    } else if (verb == "multicast") {
      std::string v;
      in >> v;
      if (v != "on" && v != "off") throw std::invalid_argument("multicast on|off");
      model_.SetMulticast(v == "on");
    } else if (verb == "stats") {
      PrintStats();
    } else if (!verb.empty()) {
      throw std::invalid_argument("unknown command '" + verb + "' (set, multicast, stats)");
    }
  }

  size_t PortOf(const std::string& host) const {
    for (size_t i = 0; i < ports_.size(); ++i) if (ports_[i].host == host) return i;
    throw std::invalid_argument("no host '" + host + "'");
  }

  void PrintStats() const {
    for (const Port& p : ports_) {
      std::fprintf(stderr, "vlab_switch: host=%s rx=%llu tx=%llu tx_errors=%llu\n", p.host.c_str(),
                   static_cast<unsigned long long>(p.rx), static_cast<unsigned long long>(p.tx),
                   static_cast<unsigned long long>(p.tx_errors));
    }
    uint64_t tx = 0;
    for (const Port& p : ports_) tx += p.tx;
    std::fprintf(stderr, "vlab_switch: dropped=%llu overflow=%llu queued=%zu late_mean_ms=%.2f late_max_ms=%.1f\n",
                 static_cast<unsigned long long>(model_.dropped()), static_cast<unsigned long long>(overflow_),
                 queue_.size(), tx ? late_sum_ns_ * 1e-6 / static_cast<double>(tx) : 0.0, late_max_ns_ * 1e-6);
  }

  static constexpr size_t kMaxQueuedBytes = 64u << 20;  // a switch buffer: beyond it, tail drop

  LinkModel model_;
  double max_runtime_s_;
  std::vector<Port> ports_;
  int control_fd_ = -1;
  std::string control_buf_;
  std::priority_queue<Pending, std::vector<Pending>, std::greater<>> queue_;
  size_t queued_bytes_ = 0;
  uint64_t order_ = 0, overflow_ = 0;
  int64_t late_sum_ns_ = 0, late_max_ns_ = 0;  // delivery after the due time (scheduling)
};

}  // namespace
}  // namespace swarm::vlab

int main(int argc, char** argv) {
  using namespace swarm::vlab;
  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
  signal(SIGPIPE, SIG_IGN);
  try {
    const Options o = ParseArgs(argc, argv);
    Switch sw(o);
    sw.Run();
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vlab_switch: %s\n", e.what());
    return 2;
  }
}
