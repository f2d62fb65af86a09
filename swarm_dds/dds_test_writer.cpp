// swarm_dds_test_writer: a separate writer process for dds_test.cpp.
//
// Joins a domain, writes one AgentStatus for --robot-id (reliable,
// transient-local, 1 s liveliness lease) and then waits to be killed; the
// test kills it with SIGKILL to check that readers notice. Exits by itself
// after --lifetime-s so a crashed test leaves nothing behind.
//
//   swarm_dds_test_writer --vendor fastdds|cyclonedds --domain N --robot-id ID
//                         [--config FILE] [--lifetime-s S]
//
// Prints "ready" on stdout once the sample is written. Exit code 2 (with the
// reason on stderr) if the participant cannot be created.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <thread>

#include "swarm_dds/dds_test_util.h"

int main(int argc, char** argv) {
  swarm::dds::ParticipantOptions options;
  std::string robot_id = "writer";
  double lifetime_s = 60.0;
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
    } else if (flag == "--lifetime-s") {
      lifetime_s = std::stod(value);
    } else {
      std::fprintf(stderr, "unknown flag %s\n", flag.c_str());
      return 1;
    }
  }
  try {
    options.name = "swarm_dds_test_writer";
    auto participant = swarm::dds::Participant::Create(options);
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
