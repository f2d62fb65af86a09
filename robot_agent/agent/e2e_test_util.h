// Test-only helpers of the robot_agent end-to-end tests (agent_e2e_test.cpp,
// agent_mixed_cli_e2e_test.cpp): spawning the agent process, collecting what
// it publishes, and the vendor pairings.
#pragma once

#include <signal.h>
#include <sys/types.h>

#include <chrono>
#include <exception>
#include <ostream>
#include <string>
#include <thread>
#include <condition_variable>
#include <mutex>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "common/child_process.h"
#include "swarm_dds/participant.h"

namespace swarm::agent::testing {

struct Observer {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<wire::AgentStatus> status;
  std::vector<wire::Telemetry> telemetry;
  std::vector<wire::RobotEvent> events;

  // Waits until pred() holds, at most `timeout`. pred runs with `mutex` held:
  // it must not lock it again (a std::mutex locked twice by one thread hangs).
  template <typename Pred>
  bool WaitFor(Pred pred, std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex);
    return changed.wait_for(lock, timeout, [&] { return pred(); });
  }
  bool LastState(wire::AgentState s) { return !status.empty() && status.back().state == s; }
};

// Reader callbacks appending each sample to `o.*field` and waking waiters.
template <typename T>
dds::ReaderCallbacks<T> Collect(Observer& o, std::vector<T> Observer::*field) {
  dds::ReaderCallbacks<T> cb;
  cb.on_sample = [&o, field](const T& sample, const dds::SampleInfo&) {
    std::lock_guard lock(o.mutex);
    (o.*field).push_back(sample);
    o.changed.notify_all();
  };
  return cb;
}

// Starts args[0] with args; stdout and stderr go to output_file if given.
// Returns the pid, or -1.
inline pid_t Spawn(const std::vector<std::string>& args, const std::string& output_file = "") {
  try {
    return common::SpawnChild(args, output_file);
  } catch (const std::exception&) {
    return -1;
  }
}

// Exit status, or -1 if it did not exit within the timeout (then it is killed).
inline int WaitExit(pid_t pid, std::chrono::milliseconds timeout) {
  const common::ChildExit exit = common::WaitChild(pid, timeout);
  return exit.timed_out ? -1 : exit.ShellCode();
}

// Kills and reaps `pid` on scope exit if it is still running (an assertion
// that returns early must not leave the agent process behind).
struct Reaper {
  pid_t pid;
  ~Reaper() { common::KillChild(pid); }
  // SIGTERM, then WaitExit within `timeout`; the process is reaped after.
  int Terminate(std::chrono::milliseconds timeout) {
    ::kill(pid, SIGTERM);
    const int code = WaitExit(pid, timeout);
    pid = -1;
    return code;
  }
};

// The test's own participant (the ground-station side) on `vendor` and `domain`.
inline std::unique_ptr<dds::Participant> JoinAsTest(dds::Vendor vendor, int domain, const std::string& name) {
  dds::ParticipantOptions opts;
  opts.vendor = vendor;
  opts.domain_id = domain;
  opts.name = name;
  return dds::Participant::Create(opts);
}

// One vendor pairing of a cross-vendor test, on its own DDS domain.
struct Pairing {
  const char* agent_vendor;
  const char* test_vendor;
  int domain;
};
// Stable ctest names (gtest would print the bytes of the pointers).
inline void PrintTo(const Pairing& p, std::ostream* os) { *os << p.agent_vendor << "/" << p.test_vendor << "/" << p.domain; }
// The test-name suffix of a pairing, for INSTANTIATE_TEST_SUITE_P:
// "cyclonedds_agent_fastdds_test".
inline std::string PairingName(const ::testing::TestParamInfo<Pairing>& info) {
  return std::string(info.param.agent_vendor) + "_agent_" + info.param.test_vendor + "_test";
}

}  // namespace swarm::agent::testing
