// swarm_dds_test_writer: a separate DDS process for dds_test.cpp.
//
// Writer (default): joins a domain, writes one AgentStatus for --robot-id
// (reliable, transient-local, 1 s liveliness lease) and then waits to be
// killed; the test kills it with SIGKILL to check that readers notice.
// Reader (--role reader): waits for an AgentStatus, prints "got ID", exits 0.
// Burst (--role burst): a write-batching participant that, once matched,
// writes a burst of --count Telemetry samples for --robot-id (seq 1..count,
// trial_id "burst<k>") and flushes it, every 300 ms.
// All exit by themselves after --lifetime-s (reader: exit code 4) so a
// crashed test leaves nothing behind.
//
//   swarm_dds_test_writer --vendor fastdds|cyclonedds --domain N --robot-id ID
//                         [--role writer|reader|burst] [--config FILE] [--lifetime-s S]
//                         [--count N]
//
// The writer prints "ready" on stdout once the sample is written. Exit code 2
// (with the reason on stderr) if the participant cannot be created.
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <thread>

#include "swarm_dds/dds_test_util.h"

// Longer than ~80 lines on purpose: the flags and the three roles (writer,
// reader, burst) of this test helper read top to bottom in one place.
int main(int argc, char** argv) {
  swarm::dds::ParticipantOptions options;
  std::string robot_id = "writer";
  double lifetime_s = 60.0;
  bool reader_role = false;
  bool burst_role = false;
  int count = 100;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const std::string value = argv[i + 1];
    if (flag == "--vendor") {
      options.vendor = swarm::dds::ParseVendor(value);
    } else if (flag == "--domain") {
      options.domain_id = std::stoi(value);
    } else if (flag == "--robot-id") {
      robot_id = value;
    } else if (flag == "--config") {
      options.config_file = value;
    } else if (flag == "--role") {
      reader_role = value == "reader";
      burst_role = value == "burst";
    } else if (flag == "--count") {
      count = std::stoi(value);
    } else if (flag == "--lifetime-s") {
      lifetime_s = std::stod(value);
    } else {
      std::fprintf(stderr, "unknown flag %s\n", flag.c_str());
      return 1;
    }
  }
  try {
    options.name = "swarm_dds_test_writer";
    options.write_batching = burst_role;
    auto participant = swarm::dds::Participant::Create(options);
    if (burst_role) {
      swarm::dds::Writer<swarm::wire::Telemetry> writer(*participant);
      const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(lifetime_s);
      for (int k = 1; std::chrono::steady_clock::now() < end; ++k) {
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        if (writer.MatchedReaders() < 1) continue;
        swarm::wire::Telemetry t;
        t.robot_id = robot_id;
        t.trial_id = "burst" + std::to_string(k);
        for (int i = 1; i <= count; ++i) {
          t.seq = static_cast<uint32_t>(i);
          t.t_ns = i;
          if (!writer.Write(t)) {
            std::fprintf(stderr, "write failed\n");
            return 3;
          }
        }
        writer.Flush();
      }
      return 0;
    }
    if (reader_role) {
      std::mutex mutex;
      std::condition_variable cv;
      std::string got;
      swarm::dds::ReaderCallbacks<swarm::wire::AgentStatus> callbacks;
      callbacks.on_sample = [&](const swarm::wire::AgentStatus& s, const swarm::dds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(mutex);
        got = s.robot_id;
        cv.notify_all();
      };
      swarm::dds::Reader<swarm::wire::AgentStatus> reader(*participant, callbacks);
      std::unique_lock<std::mutex> lock(mutex);
      if (!cv.wait_for(lock, std::chrono::duration<double>(lifetime_s), [&] { return !got.empty(); })) return 4;
      std::printf("got %s\n", got.c_str());
      return 0;
    }
    swarm::dds::Writer<swarm::wire::AgentStatus> writer(*participant);
    swarm::wire::AgentStatus status = swarm::dds::testing::MakeAgentStatus();
    status.robot_id = robot_id;
    status.dds_vendor = std::string(swarm::dds::VendorName(options.vendor));
    if (!writer.Write(status)) {
      std::fprintf(stderr, "write failed\n");
      return 3;
    }
    std::printf("ready\n");
    std::fflush(stdout);
    std::this_thread::sleep_for(std::chrono::duration<double>(lifetime_s));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarm_dds_test_writer: %s\n", e.what());
    return 2;
  }
  return 0;
}
