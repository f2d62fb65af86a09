// End to end over DDS: Tracker datagrams sent on loopback to the bridge,
// published by one DDS vendor, received by a reader of the other vendor.
// Domains 100-119 belong to these tests.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <mutex>
#include <thread>

#include "common/clock.h"
#include "common/child_process.h"
#include "common/test_util.h"
#include "swarm_dds/participant.h"
#include "vicon_bridge/bridge.h"
#include "vicon_bridge/test_bytes.h"
#include "vicon_bridge/test_udp.h"

namespace swarm::vicon {
namespace {

using testing::Bytes;
using testing::SendToLoopback;
using namespace std::chrono_literals;

class PoseCollector {
 public:
  dds::ReaderCallbacks<wire::MocapPose> Callbacks() {
    dds::ReaderCallbacks<wire::MocapPose> cb;
    cb.on_sample = [this](const wire::MocapPose& p, const dds::SampleInfo& info) {
      std::lock_guard<std::mutex> lock(mutex_);
      samples_.push_back(p);
      infos_.push_back(info);
      cv_.notify_all();
    };
    return cb;
  }
  bool WaitFor(size_t n, std::chrono::milliseconds timeout = 20s) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, timeout, [&] { return samples_.size() >= n; });
  }
  std::vector<wire::MocapPose> samples() {
    std::lock_guard<std::mutex> lock(mutex_);
    return samples_;
  }
  std::vector<dds::SampleInfo> infos() {
    std::lock_guard<std::mutex> lock(mutex_);
    return infos_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<wire::MocapPose> samples_;
  std::vector<dds::SampleInfo> infos_;
};

std::unique_ptr<dds::Participant> Join(dds::Vendor vendor, int domain) {
  dds::ParticipantOptions options;
  options.vendor = vendor;
  options.domain_id = domain;
  options.name = "vicon_bridge_test";
  return dds::Participant::Create(options);
}



void RunEndToEnd(dds::Vendor writer_vendor, dds::Vendor reader_vendor, int domain) {
  auto pub = Join(writer_vendor, domain);
  auto sub = Join(reader_vendor, domain);
  PoseCollector collector;
  dds::Reader<wire::MocapPose> reader(*sub, collector.Callbacks());
  dds::Writer<wire::MocapPose> writer(*pub);
  ASSERT_TRUE(common::testing::PollUntil([&] { return writer.MatchedReaders() > 0 && reader.MatchedWriters() > 0; }, 20s));

  UdpBridgeOptions options;
  options.udp.bind_address = "127.0.0.1";
  options.udp.port = 0;
  options.poses.frame_rate_hz = 100.0;
  SubjectMap map;
  map.AddEntry("epuck11=epuck-11");
  map.AddEntry("epuck12=epuck-12");
  UdpBridge bridge(options, map, [&](const wire::MocapPose& p) { writer.Write(p); });

  // Frame 700 split over two datagrams, with an unknown item and a filtered
  // subject; epuck12 all-zero (occluded) in frame 701.
  Bytes d1, d2, d3;
  d1.U32(700).U8(3).Object("epuck11", 1234.5, -678.0, 25.0, 0.0, 0.0, 1.0);
  d1.U8(5).U16(4).U32(0xdeadbeef);
  d1.Object("wand", 1, 2, 3, 0, 0, 0);
  d2.U32(700).U8(1).Object("epuck12", -100.0, 200.0, 25.0, 0.0, 0.0, -2.0);
  d3.U32(701).U8(2).Object("epuck11", 1235.5, -678.0, 25.0, 0.0, 0.0, 1.0).Object("epuck12", 0, 0, 0, 0, 0, 0);
  const int64_t before_ns = common::RealtimeNowNs();
  for (const auto* d : {&d1, &d2, &d3}) {
    ASSERT_TRUE(SendToLoopback(bridge.port(), d->bytes()));
    ASSERT_TRUE(bridge.PollOnce(5000));
    std::this_thread::sleep_for(5ms);  // best effort: do not outrun a slow reader
  }
  ASSERT_TRUE(collector.WaitFor(4)) << "received " << collector.samples().size();
  const auto samples = collector.samples();
  ASSERT_EQ(samples.size(), 4u);

  const wire::MocapPose& a = samples[0];
  EXPECT_EQ(a.subject, "epuck-11");
  EXPECT_EQ(a.frame, 700u);
  EXPECT_EQ(a.t_ns, 7'000'000'000);
  EXPECT_DOUBLE_EQ(a.x_m, 1.2345);
  EXPECT_DOUBLE_EQ(a.y_m, -0.678);
  EXPECT_DOUBLE_EQ(a.z_m, 0.025);
  EXPECT_NEAR(a.qz, std::sin(0.5), 1e-12);
  EXPECT_NEAR(a.qw, std::cos(0.5), 1e-12);
  EXPECT_DOUBLE_EQ(a.qx, 0.0);
  EXPECT_FALSE(a.occluded);

  const wire::MocapPose& b = samples[1];
  EXPECT_EQ(b.subject, "epuck-12");
  EXPECT_EQ(b.frame, 700u);
  EXPECT_DOUBLE_EQ(b.x_m, -0.1);
  EXPECT_NEAR(b.qz, std::sin(-1.0), 1e-12);  // -2 rad about z, w >= 0
  EXPECT_NEAR(b.qw, std::cos(-1.0), 1e-12);

  EXPECT_EQ(samples[2].frame, 701u);
  EXPECT_DOUBLE_EQ(samples[2].x_m, 1.2355);
  EXPECT_EQ(samples[3].subject, "epuck-12");
  EXPECT_TRUE(samples[3].occluded);
  EXPECT_TRUE(std::isnan(samples[3].x_m));

  // The DDS source timestamp is the bridge's write time: just after receipt.
  for (const auto& info : collector.infos()) {
    EXPECT_GE(info.source_timestamp_ns, before_ns - 1'000'000);
    EXPECT_LE(info.source_timestamp_ns, common::RealtimeNowNs() + 1'000'000);
  }
}

TEST(ViconBridgeDds, FastDdsBridgeToCycloneReader) { RunEndToEnd(dds::Vendor::kFastDds, dds::Vendor::kCycloneDds, 100); }

TEST(ViconBridgeDds, CycloneBridgeToFastDdsReader) { RunEndToEnd(dds::Vendor::kCycloneDds, dds::Vendor::kFastDds, 101); }

#ifdef VICON_BRIDGE_EXE
// The real executable: CSV replay published with Cyclone, read with Fast DDS.
TEST(ViconBridgeDds, ExecutableReplaysCsvToOtherVendor) {
  const auto path = std::filesystem::temp_directory_path() / ("vicon_bridge_e2e_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(path) << "Objects\n200\n,,Global Angle epuck11,,,Global Position epuck11,,\n"
                         "Frame,Sub Frame,RX,RY,RZ,TX,TY,TZ\n,,rad,rad,rad,mm,mm,mm\n"
                         "10,0,0,0,0.5,100,200,30\n11,0,,,,,,\n12,0,0,0,0.6,110,210,30\n";
  auto sub = Join(dds::Vendor::kFastDds, 102);
  PoseCollector collector;
  dds::Reader<wire::MocapPose> reader(*sub, collector.Callbacks());

  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl(VICON_BRIDGE_EXE, VICON_BRIDGE_EXE, "--source", "csv", path.c_str(), "--speed", "1", "--map",
            "epuck11=epuck-11", "--dds", "cyclonedds", "--domain", "102", "--wait-for-reader-s", "20",
            "--log-level", "warn", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const bool got = collector.WaitFor(3);
  const common::ChildExit exit = common::WaitChild(pid, 30s);
  std::filesystem::remove(path);
  ASSERT_TRUE(got) << "received " << collector.samples().size();
  EXPECT_EQ(exit.ShellCode(), 0) << exit.Describe();
  const auto samples = collector.samples();
  ASSERT_EQ(samples.size(), 3u);
  EXPECT_EQ(samples[0].subject, "epuck-11");
  EXPECT_EQ(samples[0].frame, 10u);
  EXPECT_EQ(samples[0].t_ns, 50'000'000);  // frame 10 at 200 Hz
  EXPECT_DOUBLE_EQ(samples[0].y_m, 0.2);
  EXPECT_TRUE(samples[1].occluded);
  EXPECT_EQ(samples[2].frame, 12u);
}

// The real executable on a live UDP stream: Fast DDS bridge, Cyclone reader;
// SIGINT ends it cleanly with the final stats line.
TEST(ViconBridgeDds, ExecutableUdpStreamStatsAndCleanSigint) {
  int port = 0;
  {
    UdpReceiverOptions probe;
    probe.bind_address = "127.0.0.1";
    probe.port = 0;
    port = UdpReceiver(probe).port();  // a free port (released again below)
  }
  const auto log = std::filesystem::temp_directory_path() / ("vicon_bridge_udp_" + std::to_string(::getpid()) + ".log");
  auto sub = Join(dds::Vendor::kCycloneDds, 103);
  PoseCollector collector;
  dds::Reader<wire::MocapPose> reader(*sub, collector.Callbacks());
  const std::string port_text = std::to_string(port);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::FILE* out = std::freopen(log.c_str(), "w", stdout);
    if (out == nullptr || ::dup2(::fileno(stdout), 2) < 0) ::_exit(126);
    ::execl(VICON_BRIDGE_EXE, VICON_BRIDGE_EXE, "--source", "udp", "--port", port_text.c_str(), "--bind",
            "127.0.0.1", "--rate-hz", "200", "--map", "epuck11=epuck-11", "--dds", "fastdds", "--domain", "103",
            "--stats-period-s", "0.2", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Stream frames until the reader has some (the bridge binds after joining DDS).
  uint32_t frame = 5000;
  const auto end = std::chrono::steady_clock::now() + 20s;
  while (collector.samples().size() < 20 && std::chrono::steady_clock::now() < end) {
    Bytes d;
    d.U32(frame++).U8(1).Object("epuck11", 500, 600, 20, 0, 0, 0);
    SendToLoopback(port, d.bytes());
    std::this_thread::sleep_for(5ms);
  }
  std::this_thread::sleep_for(300ms);  // at least one periodic stats line
  const common::ChildExit exit = common::StopChild(pid, SIGINT, 5s);
  std::ifstream in(log);
  const std::string output((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(log);
  ASSERT_GE(collector.samples().size(), 20u) << output;
  EXPECT_EQ(exit.ShellCode(), 0) << exit.Describe() << output;
  const auto first = collector.samples().front();
  EXPECT_EQ(first.subject, "epuck-11");
  EXPECT_DOUBLE_EQ(first.x_m, 0.5);
  EXPECT_EQ(first.t_ns, static_cast<int64_t>(first.frame) * 5'000'000);  // 200 Hz
  EXPECT_NE(output.find("stats window_s="), std::string::npos) << output;
  EXPECT_NE(output.find("stats final "), std::string::npos) << output;
}

TEST(ViconBridgeDds, ExecutableRejectsBadCsvNamingFileAndLine) {
  const auto path = std::filesystem::temp_directory_path() / ("vicon_bridge_bad_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(path) << "Objects\n100\n,,A,,,,,\nFrame,Sub Frame,RX,RY,RZ,TX,TY,TZ\n,,rad,rad,rad,mm,mm,mm\n1,0,a,0,0,0,0,0\n";
  const std::string command = std::string(VICON_BRIDGE_EXE) + " --source csv " + path.string() + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) output += buf;
  const int status = ::pclose(pipe);
  std::filesystem::remove(path);
  EXPECT_EQ(WEXITSTATUS(status), 2) << output;
  EXPECT_NE(output.find(path.string() + ":6: column 3 (RX of 'A')"), std::string::npos) << output;
}
#endif

}  // namespace
}  // namespace swarm::vicon
