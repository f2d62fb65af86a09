#include "common/signals.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <mutex>

namespace swarm::common {
namespace {

// Self-pipe: the handler may only do async-signal-safe things, so it sets an
// atomic and writes one byte. Waiters poll the read end, which stays readable
// (nobody reads it), so every waiter, present and future, wakes up.
std::atomic<bool> g_stop{false};
std::atomic<int> g_signals{0};
int g_pipe[2] = {-1, -1};
std::once_flag g_pipe_once;

void MakePipe() {
  if (pipe2(g_pipe, O_CLOEXEC | O_NONBLOCK) != 0) {
    g_pipe[0] = g_pipe[1] = -1;
  }
}

void Wake() {
  if (g_pipe[1] >= 0) {
    const char byte = 1;
    ssize_t unused = write(g_pipe[1], &byte, 1);  // a full pipe is already readable
    (void)unused;
  }
}

extern "C" void OnStopSignal(int signo) {
  const int saved_errno = errno;
  g_stop.store(true);
  Wake();
  if (g_signals.fetch_add(1) + 1 >= 3) signal(signo, SIG_DFL);
  errno = saved_errno;
}

}  // namespace

void InstallStopSignals() {
  std::call_once(g_pipe_once, MakePipe);
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool StopRequested() { return g_stop.load(); }

bool WaitForStop(std::chrono::nanoseconds timeout) {
  std::call_once(g_pipe_once, MakePipe);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!g_stop.load()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    pollfd fd{g_pipe[0], POLLIN, 0};
    // Round up so a sub-millisecond remainder does not spin.
    poll(&fd, 1, static_cast<int>(left.count()) + 1);
  }
  return g_stop.load();
}

void RequestStop() {
  std::call_once(g_pipe_once, MakePipe);
  g_stop.store(true);
  Wake();
}

void ResetStopForTesting() {
  std::call_once(g_pipe_once, MakePipe);
  g_stop.store(false);
  g_signals.store(0);
  char buf[64];
  while (read(g_pipe[0], buf, sizeof(buf)) > 0) {
  }
}

}  // namespace swarm::common
