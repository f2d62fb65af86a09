// swarm_dds tests: real participants on loopback, one DDS domain per test
// (10-39 and 140-149, this component's ranges) so ctest can run them in parallel.
#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "common/child_process.h"
#include "common/clock.h"
#include "swarm_dds/backend.h"
#include "swarm_dds/dds_test_util.h"
#include "swarm_dds/participant.h"

namespace swarm::dds {
namespace {

using namespace std::chrono_literals;
using testing::Collector;
using Clock = std::chrono::steady_clock;

constexpr Vendor kFast = Vendor::kFastDds;
constexpr Vendor kCyclone = Vendor::kCycloneDds;

std::unique_ptr<Participant> Make(Vendor vendor, int domain, const std::string& name = "swarm_dds_test") {
  ParticipantOptions options;
  options.vendor = vendor;
  options.domain_id = domain;
  options.name = name;
  return Participant::Create(options);
}

// Writes `sample` until the reader has it (best-effort topics may drop the
// first samples while discovery completes), then checks every field.
template <typename T>
void ExpectDelivered(Participant& writer_side, Participant& reader_side, const T& sample) {
  SCOPED_TRACE(std::string(Topic(TopicOf<T>::kId).name));
  Collector<T> collector(reader_side);
  Writer<T> writer(writer_side);
  const auto deadline = Clock::now() + 30s;
  do {
    ASSERT_TRUE(writer.Write(sample));
  } while (!collector.WaitForSamples(1, 100ms) && Clock::now() < deadline);
  const std::vector<T> got = collector.samples();
  ASSERT_FALSE(got.empty()) << "nothing received";
  EXPECT_EQ(got.front(), sample);
  // Both times are wall-clock ns on this host: within a minute of now.
  const SampleInfo info = collector.infos().front();
  const double now_ns = static_cast<double>(common::RealtimeNowNs());
  EXPECT_NEAR(static_cast<double>(info.receive_ns), now_ns, 60e9);
  EXPECT_NEAR(static_cast<double>(info.source_timestamp_ns), now_ns, 60e9);
  EXPECT_LE(info.source_timestamp_ns, info.receive_ns + 1'000'000);
}

void ExpectEveryTypeDelivered(Vendor writer_vendor, Vendor reader_vendor, int domain) {
  auto w = Make(writer_vendor, domain, "writer");
  auto r = writer_vendor == reader_vendor ? nullptr : Make(reader_vendor, domain, "reader");
  Participant& rp = r ? *r : *w;
  ExpectDelivered(*w, rp, testing::MakeTrialCommand(1));
  ExpectDelivered(*w, rp, testing::MakeAgentStatus(2));
  ExpectDelivered(*w, rp, testing::MakeTelemetry(3));
  ExpectDelivered(*w, rp, testing::MakeRobotEvent(4));
  ExpectDelivered(*w, rp, testing::MakeMocapPose(5));
  ExpectDelivered(*w, rp, testing::MakeVirtualProximity(6));
  ExpectDelivered(*w, rp, testing::MakeBodySensors(7));
  ExpectDelivered(*w, rp, testing::MakeBodyCommand(8));
}

TEST(Vendor, ParsesNamesAndRejectsOthers) {
  EXPECT_EQ(ParseVendor("fastdds"), kFast);
  EXPECT_EQ(ParseVendor("cyclonedds"), kCyclone);
  EXPECT_EQ(VendorName(kFast), "fastdds");
  EXPECT_EQ(VendorName(kCyclone), "cyclonedds");
  try {
    ParseVendor("opendds");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("opendds"), std::string::npos);
  }
}

TEST(Participant, RejectsBadDomainId) {
  ParticipantOptions options;
  options.domain_id = 300;
  EXPECT_THROW(Participant::Create(options), std::invalid_argument);
}

TEST(Participant, ReportsVendorAndDomain) {
  auto f = Make(kFast, 38);
  auto c = Make(kCyclone, 38);
  EXPECT_EQ(f->vendor(), kFast);
  EXPECT_EQ(c->vendor(), kCyclone);
  EXPECT_EQ(f->domain_id(), 38);
  EXPECT_EQ(c->domain_id(), 38);
}

// Participants in one process use the shared participant plus a second one
// for a different vendor; samples cross the vendors over UDP on loopback.
TEST(RoundTrip, FastDdsEveryType) { ExpectEveryTypeDelivered(kFast, kFast, 10); }
TEST(RoundTrip, CycloneDdsEveryType) { ExpectEveryTypeDelivered(kCyclone, kCyclone, 11); }
TEST(CrossVendor, FastToCycloneEveryType) { ExpectEveryTypeDelivered(kFast, kCyclone, 12); }
TEST(CrossVendor, CycloneToFastEveryType) { ExpectEveryTypeDelivered(kCyclone, kFast, 13); }

// A reader created after the command was written still receives it.
void ExpectLateJoinerGetsTrial(Vendor writer_vendor, Vendor reader_vendor, int domain) {
  auto w = Make(writer_vendor, domain, "gs");
  Writer<wire::TrialCommand> writer(*w);
  const wire::TrialCommand old_command = testing::MakeTrialCommand(1);
  wire::TrialCommand command = testing::MakeTrialCommand(1);
  command.seq += 1;  // keep-last 1: only the newest of the trial is kept
  ASSERT_TRUE(writer.Write(old_command));
  ASSERT_TRUE(writer.Write(command));
  auto r = Make(reader_vendor, domain, "late_agent");
  Collector<wire::TrialCommand> late(*r);
  ASSERT_TRUE(late.WaitForSamples(1, 30s));
  EXPECT_EQ(late.samples().front(), command);
}

TEST(TransientLocal, LateJoinerGetsTrialFastToFast) { ExpectLateJoinerGetsTrial(kFast, kFast, 14); }
TEST(TransientLocal, LateJoinerGetsTrialCycloneToCyclone) { ExpectLateJoinerGetsTrial(kCyclone, kCyclone, 15); }
TEST(TransientLocal, LateJoinerGetsTrialFastToCyclone) { ExpectLateJoinerGetsTrial(kFast, kCyclone, 16); }
TEST(TransientLocal, LateJoinerGetsTrialCycloneToFast) { ExpectLateJoinerGetsTrial(kCyclone, kFast, 17); }

// Events are transient-local: a recorder that joins after a robot's first
// events (or is restarted) still gets every one of them, in order.
void ExpectLateJoinerGetsEveryEvent(Vendor writer_vendor, Vendor reader_vendor, int domain) {
  constexpr int kEvents = 200;
  auto w = Make(writer_vendor, domain, "agent");
  Writer<wire::RobotEvent> writer(*w);
  for (int i = 0; i < kEvents; ++i) ASSERT_TRUE(writer.Write(testing::MakeRobotEvent(i))) << "event " << i;
  auto r = Make(reader_vendor, domain, "late_recorder");
  Collector<wire::RobotEvent> late(*r);
  ASSERT_TRUE(late.WaitForSamples(kEvents, 30s)) << "got " << late.samples().size() << " of " << kEvents;
  const std::vector<wire::RobotEvent> got = late.samples();
  ASSERT_EQ(got.size(), static_cast<size_t>(kEvents));
  for (int i = 0; i < kEvents; ++i) ASSERT_EQ(got[i], testing::MakeRobotEvent(i)) << "at " << i;
}

TEST(TransientLocal, LateJoinerGetsEveryEventFastToFast) { ExpectLateJoinerGetsEveryEvent(kFast, kFast, 140); }
TEST(TransientLocal, LateJoinerGetsEveryEventCycloneToCyclone) {
  ExpectLateJoinerGetsEveryEvent(kCyclone, kCyclone, 141);
}
TEST(TransientLocal, LateJoinerGetsEveryEventFastToCyclone) { ExpectLateJoinerGetsEveryEvent(kFast, kCyclone, 142); }
TEST(TransientLocal, LateJoinerGetsEveryEventCycloneToFast) { ExpectLateJoinerGetsEveryEvent(kCyclone, kFast, 143); }

// Reliable keep-all: a burst of 10,000 events arrives complete and in order.
void ExpectEventBurst(Vendor writer_vendor, Vendor reader_vendor, int domain) {
  constexpr int kEvents = 10'000;
  auto w = Make(writer_vendor, domain, "agent");
  auto r = Make(reader_vendor, domain, "recorder");
  Collector<wire::RobotEvent> collector(*r);
  Writer<wire::RobotEvent> writer(*w);
  const auto deadline = Clock::now() + 30s;
  while ((writer.MatchedReaders() < 1 || collector.reader().MatchedWriters() < 1) && Clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_GE(writer.MatchedReaders(), 1);
  for (int i = 0; i < kEvents; ++i) {
    ASSERT_TRUE(writer.Write(testing::MakeRobotEvent(i))) << "event " << i;
  }
  ASSERT_TRUE(collector.WaitForSamples(kEvents, 120s)) << "got " << collector.samples().size();
  const std::vector<wire::RobotEvent> got = collector.samples();
  ASSERT_EQ(got.size(), static_cast<size_t>(kEvents));
  for (int i = 0; i < kEvents; ++i) {
    ASSERT_EQ(got[i].seq, static_cast<uint32_t>(i)) << "out of order or lost at " << i;
  }
  EXPECT_EQ(got.back(), testing::MakeRobotEvent(kEvents - 1));
}

TEST(EventBurst, TenThousandFastToCyclone) { ExpectEventBurst(kFast, kCyclone, 18); }
TEST(EventBurst, TenThousandCycloneToFast) { ExpectEventBurst(kCyclone, kFast, 19); }
TEST(EventBurst, TenThousandFastToFast) { ExpectEventBurst(kFast, kFast, 20); }
TEST(EventBurst, TenThousandCycloneToCyclone) { ExpectEventBurst(kCyclone, kCyclone, 21); }

// --- the writer process --------------------------------------------------

// A child process (its stdout piped to us); killed when destroyed.
class ChildProcess {
 public:
  explicit ChildProcess(std::vector<std::string> args, std::vector<std::pair<std::string, std::string>> env = {}) {
    int out[2];
    if (pipe(out) != 0) throw std::runtime_error("pipe");
    pid_ = fork();
    if (pid_ == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the test
      dup2(out[1], STDOUT_FILENO);
      close(out[0]);
      close(out[1]);
      for (const auto& [k, v] : env) setenv(k.c_str(), v.c_str(), 1);
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execvp(argv[0], argv.data());
      _exit(127);
    }
    close(out[1]);
    stdout_fd_ = out[0];
  }
  ~ChildProcess() {
    Kill();
    close(stdout_fd_);
  }

  // Reads the child's stdout until it contains `text`; false if it closed first.
  bool WaitForOutput(const std::string& text) {
    char buf[256];
    ssize_t n;
    while (output_.find(text) == std::string::npos && (n = read(stdout_fd_, buf, sizeof(buf))) > 0) {
      output_.append(buf, static_cast<size_t>(n));
    }
    return output_.find(text) != std::string::npos;
  }
  bool WaitReady() { return WaitForOutput("ready"); }
  pid_t pid() const { return pid_; }
  void Kill() {
    common::KillChild(pid_);
    pid_ = -1;
  }
  // Waits (up to 30 s) for the child to exit by itself; returns its exit code.
  int Wait() {
    const common::ChildExit exit = common::WaitChild(pid_, 30s);
    pid_ = -1;
    return exit.exit_code;
  }

 private:
  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  std::string output_;
};

// swarm_dds_test_writer as a writer (or, with role "reader", a reader).
std::vector<std::string> HelperArgs(Vendor vendor, int domain, const std::string& robot_id,
                                    const std::string& config = "", const std::string& role = "writer") {
  std::vector<std::string> args = {SWARM_DDS_TEST_WRITER, "--vendor", std::string(VendorName(vendor)),
                                   "--domain", std::to_string(domain), "--robot-id", robot_id, "--role", role};
  if (!config.empty()) {
    args.push_back("--config");
    args.push_back(config);
  }
  return args;
}

class WriterProcess : public ChildProcess {
 public:
  WriterProcess(Vendor vendor, int domain, const std::string& robot_id, const std::string& config = "",
                std::vector<std::pair<std::string, std::string>> env = {})
      : ChildProcess(HelperArgs(vendor, domain, robot_id, config), std::move(env)) {}
};

std::string WriteTempFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// Killing the writer process is seen by the reader within 2 s, both as a
// liveliness change and as the loss of its status instance. (Across hosts
// the virtual lab asserts 1.5 s: vlab.kill.*, vlab.idlekill.*.)
void ExpectKilledWriterReported(Vendor writer_vendor, Vendor reader_vendor, int domain) {
  auto r = Make(reader_vendor, domain, "ground_station");
  Collector<wire::AgentStatus> status(*r);
  WriterProcess child(writer_vendor, domain, "doomed");
  ASSERT_TRUE(child.WaitReady());
  ASSERT_TRUE(status.WaitUntil([&] {
    return !status.samples_locked().empty() && !status.liveliness_locked().empty() &&
           status.liveliness_locked().back().alive_count >= 1;
  }, 30s)) << "writer process never seen alive";
  EXPECT_EQ(status.samples().front().robot_id, "doomed");

  const auto t0 = Clock::now();
  child.Kill();
  const bool seen = status.WaitUntil([&] { return status.liveliness_locked().back().alive_count == 0; }, 10s);
  const auto elapsed = Clock::now() - t0;
  ASSERT_TRUE(seen) << "loss never reported";
  std::printf("writer loss reported after %.3f s\n", std::chrono::duration<double>(elapsed).count());
  EXPECT_LT(elapsed, 2s) << "reported after " << std::chrono::duration<double>(elapsed).count() << " s";
  // Either as a liveliness loss (not_alive_count) or as the writer's removal
  // when its participant's 1 s lease runs out, whichever Fast DDS sees first:
  // both end in alive_count 0 and on_instance_lost.
  EXPECT_TRUE(status.WaitUntil([&] { return !status.lost_locked().empty(); }, 2s)) << "no on_instance_lost";
  if (!status.lost().empty()) {
    EXPECT_EQ(status.lost().front(), "doomed");
  }
}

TEST(Liveliness, KilledFastDdsWriterSeenByFastDds) { ExpectKilledWriterReported(kFast, kFast, 22); }
TEST(Liveliness, KilledCycloneWriterSeenByCyclone) { ExpectKilledWriterReported(kCyclone, kCyclone, 23); }
TEST(Liveliness, KilledFastDdsWriterSeenByCyclone) { ExpectKilledWriterReported(kFast, kCyclone, 24); }
TEST(Liveliness, KilledCycloneWriterSeenByFastDds) { ExpectKilledWriterReported(kCyclone, kFast, 25); }

// A Fast DDS writer whose liveliness lapses while its participant is still
// within its lease (a process stalled for 2 s, a participant lease of 5 s from
// its profile) is not reported lost: Fast DDS 2.9 asserts every remote
// AUTOMATIC writer at once on any participant's liveliness message, so one
// lapse says nothing about one writer (a single stall of that traffic once made
// every robot "lost" in the same millisecond). Loss is the writer's removal:
// its participant's lease running out, or the writer going away.
constexpr const char* kFastLongLease = R"(<?xml version="1.0" encoding="UTF-8" ?>
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <participant profile_name="long_lease" is_default_profile="true">
    <rtps><builtin><discovery_config>
      <leaseDuration><sec>5</sec></leaseDuration>
      <leaseAnnouncement><nanosec>100000000</nanosec></leaseAnnouncement>
    </discovery_config></builtin></rtps>
  </participant>
</profiles>
)";

TEST(Liveliness, StalledFastDdsWriterWithinItsParticipantLeaseIsNotLost) {
  auto r = Make(kFast, 144, "ground_station");
  Collector<wire::AgentStatus> status(*r);
  WriterProcess child(kFast, 144, "stalled", WriteTempFile("swarm_dds_long_lease.xml", kFastLongLease));
  ASSERT_TRUE(child.WaitReady());
  ASSERT_TRUE(status.WaitUntil([&] {
    return !status.samples_locked().empty() && !status.liveliness_locked().empty() &&
           status.liveliness_locked().back().alive_count >= 1;
  }, 30s)) << "writer process never seen alive";
  ASSERT_EQ(kill(child.pid(), SIGSTOP), 0);
  // The writer's 1 s liveliness lease lapses; its participant's 5 s does not.
  const bool lapsed = status.WaitUntil([&] { return status.liveliness_locked().back().not_alive_count >= 1; }, 4s);
  ASSERT_EQ(kill(child.pid(), SIGCONT), 0);
  ASSERT_TRUE(lapsed) << "the writer's liveliness never lapsed: the case was not exercised";
  EXPECT_TRUE(status.WaitUntil([&] { return status.liveliness_locked().back().alive_count >= 1; }, 10s))
      << "liveliness never came back";
  EXPECT_TRUE(status.lost().empty()) << "reported lost: " << status.lost().front();
}

// A writer on one domain is not seen on another; a reader on the writer's own
// domain is the control that the writer did publish.
TEST(Isolation, OtherDomainSeesNothing) {
  auto fast_a = Make(kFast, 26);
  auto cyclone_a = Make(kCyclone, 26);
  auto fast_b = Make(kFast, 27);
  auto cyclone_b = Make(kCyclone, 27);
  Collector<wire::Telemetry> fast_same(*fast_a);
  Collector<wire::Telemetry> cyclone_same(*cyclone_a);
  Collector<wire::Telemetry> fast_other(*fast_b);
  Collector<wire::Telemetry> cyclone_other(*cyclone_b);
  Writer<wire::Telemetry> fast_writer(*fast_a);
  Writer<wire::Telemetry> cyclone_writer(*cyclone_a);
  const auto deadline = Clock::now() + 30s;
  for (int i = 0; Clock::now() < deadline; ++i) {
    fast_writer.Write(testing::MakeTelemetry(i));
    cyclone_writer.Write(testing::MakeTelemetry(i));
    // Both vendors on domain A heard both writers plenty of times.
    if (fast_same.samples().size() >= 100 && cyclone_same.samples().size() >= 100) break;
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_GE(fast_same.samples().size(), 100u);
  ASSERT_GE(cyclone_same.samples().size(), 100u);
  EXPECT_EQ(fast_other.samples().size(), 0u);
  EXPECT_EQ(cyclone_other.samples().size(), 0u);
  EXPECT_EQ(fast_other.reader().MatchedWriters(), 0);
  EXPECT_EQ(cyclone_other.reader().MatchedWriters(), 0);
}

// Unregistering an instance reaches the reader as on_instance_lost(key).
// Within one vendor only: across vendors the unregister message does not
// interoperate (Fast DDS 2.9 sends only an MD5 key hash, which Cyclone cannot
// map back to a key; Cyclone sends no key hash, which Fast DDS requires).
void ExpectUnregisterReported(Vendor vendor, int domain) {
  auto p = Make(vendor, domain, "agent");
  Collector<wire::AgentStatus> collector(*p);
  Writer<wire::AgentStatus> writer(*p);
  const wire::AgentStatus status = testing::MakeAgentStatus(5);
  ASSERT_TRUE(writer.Write(status));
  ASSERT_TRUE(collector.WaitForSamples(1, 30s));
  writer.Unregister(status);
  ASSERT_TRUE(collector.WaitUntil([&] { return !collector.lost_locked().empty(); }, 30s));
  EXPECT_EQ(collector.lost().front(), status.robot_id);
}

TEST(InstanceLost, UnregisterFastDds) { ExpectUnregisterReported(kFast, 30); }
TEST(InstanceLost, UnregisterCyclone) { ExpectUnregisterReported(kCyclone, 31); }

// A writer that goes away cleanly is reported as the loss of its instances,
// across vendors too. `with_participant`: the participant goes too (an agent
// shutting down). A Fast DDS 2.9 reader does not see a Cyclone writer's own
// deletion while the Cyclone participant lives on (it never unmatches it;
// docs/design.md section 12), so that direction is tested as the agent's
// shutdown, writer and participant.
void ExpectWriterGoneReported(Vendor writer_vendor, Vendor reader_vendor, int domain, bool with_participant) {
  auto w = Make(writer_vendor, domain, "agent");
  auto r = Make(reader_vendor, domain, "gs");
  Collector<wire::AgentStatus> collector(*r);
  auto writer = std::make_unique<Writer<wire::AgentStatus>>(*w);
  const wire::AgentStatus status = testing::MakeAgentStatus(6);
  ASSERT_TRUE(writer->Write(status));
  ASSERT_TRUE(collector.WaitForSamples(1, 30s));
  writer.reset();
  if (with_participant) w.reset();
  ASSERT_TRUE(collector.WaitUntil([&] { return !collector.lost_locked().empty(); }, 30s));
  EXPECT_EQ(collector.lost().front(), status.robot_id);
}

TEST(InstanceLost, WriterGoneFastToCyclone) { ExpectWriterGoneReported(kFast, kCyclone, 32, false); }
TEST(InstanceLost, AgentGoneCycloneToFast) { ExpectWriterGoneReported(kCyclone, kFast, 33, true); }

// --- vendor configuration passthrough --------------------------------------

// A Fast DDS profile that keeps only the shared-memory transport. Its
// participant can no longer reach Cyclone DDS (UDP only), so a Cyclone reader
// that hears an unconfigured writer process on the same domain must not hear
// the configured one. (Whether a default Fast DDS participant still finds it
// over shared memory varies, so that is not checked.)
constexpr const char* kFastShmOnly = R"(<?xml version="1.0" encoding="UTF-8" ?>
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor><transport_id>shm</transport_id><type>SHM</type></transport_descriptor>
  </transport_descriptors>
  <participant profile_name="shm_only" is_default_profile="true">
    <rtps>
      <userTransports><transport_id>shm</transport_id></userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
)";

bool HasRobot(const std::vector<wire::AgentStatus>& samples, const std::string& id) {
  for (const auto& s : samples) {
    if (s.robot_id == id) return true;
  }
  return false;
}

void ExpectFastShmOnlyApplied(int domain, const std::string& config,
                              std::vector<std::pair<std::string, std::string>> env) {
  auto cyclone = Make(kCyclone, domain);
  Collector<wire::AgentStatus> cyclone_reader(*cyclone);
  {
    WriterProcess control(kFast, domain, "control");
    ASSERT_TRUE(control.WaitReady());
    ASSERT_TRUE(cyclone_reader.WaitUntil([&] { return HasRobot(cyclone_reader.samples_locked(), "control"); }, 30s));
  }
  WriterProcess configured(kFast, domain, "configured", config, std::move(env));
  ASSERT_TRUE(configured.WaitReady());
  // Grace period in which an unconfigured writer would have been heard.
  EXPECT_FALSE(cyclone_reader.WaitUntil([&] { return HasRobot(cyclone_reader.samples_locked(), "configured"); }, 3s));
}

TEST(Config, FastDdsConfigFileIsApplied) {
  ExpectFastShmOnlyApplied(34, WriteTempFile("swarm_dds_shm_only.xml", kFastShmOnly), {});
}

TEST(Config, FastDdsProfilesEnvIsApplied) {
  ExpectFastShmOnlyApplied(35, "",
                           {{"FASTRTPS_DEFAULT_PROFILES_FILE", WriteTempFile("swarm_dds_shm_env.xml", kFastShmOnly)}});
}

// A Cyclone configuration naming an interface that does not exist makes the
// participant fail: proof the configuration is read.
constexpr const char* kCycloneBadInterface = R"(<?xml version="1.0" encoding="UTF-8" ?>
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any"><General><Interfaces><NetworkInterface name="no_such_nic0"/></Interfaces></General></Domain>
</CycloneDDS>
)";

TEST(Config, CycloneConfigFileIsApplied) {
  const std::string path = WriteTempFile("swarm_dds_bad_nic.xml", kCycloneBadInterface);
  WriterProcess child(kCyclone, 38, "x", path);
  EXPECT_EQ(child.Wait(), 2);
}

TEST(Config, CycloneUriEnvIsApplied) {
  const std::string path = WriteTempFile("swarm_dds_bad_nic_env.xml", kCycloneBadInterface);
  WriterProcess child(kCyclone, 38, "x", "", {{"CYCLONEDDS_URI", "file://" + path}});
  EXPECT_EQ(child.Wait(), 2);
}

TEST(Config, MissingConfigFileNamesIt) {
  for (Vendor v : {kFast, kCyclone}) {
    ParticipantOptions options;
    options.vendor = v;
    options.domain_id = 38;  // never joins
    options.config_file = "/nonexistent/swarm.xml";
    try {
      Participant::Create(options);
      ADD_FAILURE() << "no throw for " << VendorName(v);
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("/nonexistent/swarm.xml"), std::string::npos) << e.what();
    }
  }
}

// The example configurations in swarm_dds/config/, pointed at loopback.
std::string ExampleConfig(const std::string& name, const std::vector<std::pair<std::string, std::string>>& edits) {
  std::ifstream in(std::string(SWARM_DDS_CONFIG_DIR) + "/" + name);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_FALSE(text.empty()) << name;
  for (const auto& [from, to] : edits) {
    size_t at;
    while ((at = text.find(from)) != std::string::npos) text.replace(at, from.size(), to);
  }
  return WriteTempFile("swarm_dds_example_" + name, text);
}

// Lab WiFi without multicast, mixed vendors: both sides discover by unicast
// to a peer list (the example configs, with every peer on loopback).
TEST(Config, UnicastPeersAcrossVendors) {
  const std::string cyclone = ExampleConfig("cyclonedds_peers.xml", {{"192.168.1.10", "127.0.0.1"},
                                                                     {"192.168.1.21", "127.0.0.1"},
                                                                     {"192.168.1.22", "127.0.0.1"}});
  const std::string fast = ExampleConfig("fastdds_peers.xml", {{"192.168.1.10", "127.0.0.1"},
                                                               {"192.168.1.21", "127.0.0.1"},
                                                               {"192.168.1.22", "127.0.0.1"}});
  WriterProcess writer(kCyclone, 36, "cyclone_unicast", cyclone);
  ASSERT_TRUE(writer.WaitReady());
  ChildProcess fast_reader(HelperArgs(kFast, 36, "r", fast, "reader"));
  EXPECT_TRUE(fast_reader.WaitForOutput("got cyclone_unicast"));
  ChildProcess cyclone_reader(HelperArgs(kCyclone, 36, "r", cyclone, "reader"));
  EXPECT_TRUE(cyclone_reader.WaitForOutput("got cyclone_unicast"));
}

// The same-host, Fast DDS-only example (shared memory only, deep port queue)
// loads and connects two Fast DDS processes.
TEST(Config, FastDdsShmOnlyExampleConnects) {
  const std::string shm = std::string(SWARM_DDS_CONFIG_DIR) + "/fastdds_shm_only.xml";
  WriterProcess writer(kFast, 38, "over_shm", shm);
  ASSERT_TRUE(writer.WaitReady());
  ChildProcess reader(HelperArgs(kFast, 38, "r", shm, "reader"));
  EXPECT_TRUE(reader.WaitForOutput("got over_shm"));
}

// Fast DDS through a discovery server (what `fastdds discovery` runs;
// Debian package fastdds-tools), configured by the example XML and by
// ROS_DISCOVERY_SERVER. The server binary is started directly: the `fastdds`
// Python wrapper would leave it running when killed.
TEST(Config, FastDdsDiscoveryServer) {
  if (std::system("command -v fast-discovery-server > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "fast-discovery-server (package fastdds-tools) not installed";
  }
  const std::string port = "21839";  // this test's own port (domain 39)
  const std::string client = ExampleConfig("fastdds_discovery_client.xml",
                                           {{"192.168.1.10", "127.0.0.1"}, {"11811", port}});
  ChildProcess server({"fast-discovery-server", "-i", "0", "-l", "127.0.0.1", "-p", port});
  ASSERT_TRUE(server.WaitForOutput("Server is running"));
  WriterProcess writer(kFast, 39, "via_server", client);
  ASSERT_TRUE(writer.WaitReady());
  ChildProcess by_file(HelperArgs(kFast, 39, "r", client, "reader"));
  EXPECT_TRUE(by_file.WaitForOutput("got via_server"));
  ChildProcess by_env(HelperArgs(kFast, 39, "r", "", "reader"), {{"ROS_DISCOVERY_SERVER", "127.0.0.1:" + port}});
  EXPECT_TRUE(by_env.WaitForOutput("got via_server"));
}

// --- write batching, keep-all readers, receive buffers ----------------------

// A write-batching writer process sends bursts of 200 samples of one robot
// (beyond the topic's keep-last 16), several per datagram; a keep-all reader
// gets a whole burst, in order. Fails if Flush() does not send, if
// batched datagrams do not decode, or if the reader history drops samples.
void ExpectBatchedBurstWhole(Vendor writer_vendor, Vendor reader_vendor, int domain) {
  constexpr uint32_t kCount = 200;  // > the topic depth (16), <= kBatchingWriterDepth
  auto r = Make(reader_vendor, domain, "recorder");
  ReaderOptions keep_all;
  keep_all.keep_all = true;
  Collector<wire::Telemetry> telemetry(*r, keep_all);
  std::vector<std::string> args = HelperArgs(writer_vendor, domain, "bursty", "", "burst");
  args.insert(args.end(), {"--count", std::to_string(kCount), "--lifetime-s", "60"});
  ChildProcess child(args);
  // Some burst (the first may be cut while discovery completes) is whole.
  std::string whole;
  const bool got = telemetry.WaitUntil([&] {
    const auto& samples = telemetry.samples_locked();
    std::string burst;
    uint32_t next = 1;
    for (const wire::Telemetry& t : samples) {
      if (t.trial_id != burst) {
        burst = t.trial_id;
        next = 1;
      }
      next = t.seq == next ? next + 1 : kCount + 2;  // a gap spoils the burst
      if (next == kCount + 1) {
        whole = burst;
        return true;
      }
    }
    return false;
  }, 60s);
  EXPECT_TRUE(got) << "no burst of " << kCount << " arrived whole; got " << telemetry.samples().size() << " samples";
}

TEST(WriteBatching, BurstArrivesWholeCyclone) { ExpectBatchedBurstWhole(kCyclone, kCyclone, 28); }
TEST(WriteBatching, BurstArrivesWholeFastDds) { ExpectBatchedBurstWhole(kFast, kFast, 29); }
TEST(WriteBatching, BurstArrivesWholeCycloneToFastDds) { ExpectBatchedBurstWhole(kCyclone, kFast, 37); }

// The UDP sockets a participant opens to receive get the asked buffer
// (clamped to net.core.rmem_max; Linux reports twice the size set).
std::vector<int> UdpSocketBuffers() {
  std::vector<int> sizes;
  for (int fd = 0; fd < 4096; ++fd) {
    int type = 0;
    socklen_t len = sizeof(type);
    if (getsockopt(fd, SOL_SOCKET, SO_TYPE, &type, &len) != 0 || type != SOCK_DGRAM) continue;
    int size = 0;
    len = sizeof(size);
    if (getsockopt(fd, SOL_SOCKET, SO_RCVBUF, &size, &len) == 0) sizes.push_back(size);
  }
  return sizes;
}

void ExpectReceiveBufferApplied(Vendor vendor, int domain) {
  int64_t rmem_max = 0;
  std::ifstream("/proc/sys/net/core/rmem_max") >> rmem_max;
  ASSERT_GT(rmem_max, 0);
  // An odd size no default produces, within the cap.
  const int64_t asked = std::min<int64_t>(rmem_max, 1'500'000) - 4096;
  ParticipantOptions options;
  options.vendor = vendor;
  options.domain_id = domain;
  options.socket_receive_buffer_bytes = asked;
  const std::vector<int> before = UdpSocketBuffers();
  auto p = Participant::Create(options);
  const std::vector<int> after = UdpSocketBuffers();
  const auto with_asked = [&](const std::vector<int>& v) {
    return std::count(v.begin(), v.end(), static_cast<int>(2 * asked));
  };
  EXPECT_GT(with_asked(after), with_asked(before)) << "no new UDP socket with SO_RCVBUF " << 2 * asked;
}

TEST(ReceiveBuffer, FastDdsSocketsGetTheAskedSize) { ExpectReceiveBufferApplied(kFast, 38); }
TEST(ReceiveBuffer, CycloneSocketsGetTheAskedSize) { ExpectReceiveBufferApplied(kCyclone, 38); }

TEST(ReceiveBuffer, ClampedToTheKernelCap) {
  int64_t rmem_max = 0;
  std::ifstream("/proc/sys/net/core/rmem_max") >> rmem_max;
  ASSERT_GT(rmem_max, 0);
  EXPECT_EQ(detail::ReceiveBufferBytes(0), 0);
  EXPECT_EQ(detail::ReceiveBufferBytes(rmem_max), rmem_max);
  EXPECT_EQ(detail::ReceiveBufferBytes(rmem_max + 1), rmem_max);
}

TEST(ReceiveBuffer, BadSizeNamesTheField) {
  ParticipantOptions options;
  options.socket_receive_buffer_bytes = -1;
  try {
    Participant::Create(options);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("socket_receive_buffer_bytes"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace swarm::dds
