// Clean shutdown on SIGINT / SIGTERM.
//
// InstallStopSignals() routes both signals to a process-wide stop flag.
// Main loops poll StopRequested() or block in WaitForStop(timeout), then
// return normally so destructors run (DDS participants leave the domain,
// logs are flushed and closed). A second signal while stopping does not kill
// the process; the third restores the default action so a hung process can
// still be killed with Ctrl-C.
#pragma once

#include <chrono>

namespace swarm::common {

// Installs the handlers (idempotent).
void InstallStopSignals();

// True once SIGINT/SIGTERM arrived or RequestStop() was called.
bool StopRequested();

// Blocks until a stop is requested or `timeout` elapses; returns
// StopRequested(). Safe from several threads at once.
bool WaitForStop(std::chrono::nanoseconds timeout);

// Requests a stop from code (e.g. a trial ended), waking every waiter.
void RequestStop();

// Tests only: clears the stop request.
void ResetStopForTesting();

}  // namespace swarm::common
