// End to end through the robot_agent binary, for the two issue-9 hand-offs:
//   - mixed trials: a sim-like test participant publishes sim/virtual_ir for
//     this robot and for another one; the agent (replay body, constant known
//     hardware IR) must publish Telemetry.ir = hardware + its own virtual IR
//     (virtual_ir_mixer.h), never the other robot's, and drop back to the
//     hardware IR when the virtual stream stops. Across vendors.
//   - `epuck_calibrate_camera` learns thresholds from synthetic frames and
//     writes the camera YAML; robot_agent's run flags keep working.
// DDS domains 130-134 belong to these tests.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <ostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "common/test_util.h"
#include "robot_agent/agent/e2e_test_util.h"
#include "robot_agent/camera/camera_config.h"
#include "robot_agent/camera/synthetic_frames.h"
#include "swarm_dds/participant.h"

extern char** environ;

namespace swarm::agent {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using testing::Pairing;
using testing::PairingName;
using testing::Reaper;
using testing::Spawn;
using testing::WaitExit;
using Ir = std::array<uint16_t, 8>;

// Spawns `args`; stdout and stderr go to `output_file` if given.

// Exit status, or -1 if it did not exit within the timeout (then it is killed).

// Runs `args` to completion: exit status (-1 on timeout) and its output.
int RunToExit(const std::vector<std::string>& args, const fs::path& output_file, std::string* output = nullptr) {
  const pid_t pid = Spawn(args, output_file.string());
  if (pid <= 0) return -1;
  const int rc = WaitExit(pid, 60s);
  if (output != nullptr) {
    std::ifstream in(output_file);
    std::stringstream ss;
    ss << in.rdbuf();
    *output = ss.str();
  }
  return rc;
}

// A per-test temporary folder (ctest runs the cases in parallel processes).
class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() / ("robot_agent_mixed_cli_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// ---------------------------------------------------------------------------
// Mixed trials.

constexpr Ir kHardware{10, 20, 30, 40, 50, 60, 70, 80};         // the replay script's, every tick
constexpr Ir kOwnVirtual{100, 0, 5, 0, 0, 0, 0, 1};              // for epuck-11 (the agent)
constexpr Ir kOtherVirtual{3000, 3000, 3000, 3000, 3000, 3000, 3000, 3000};  // for epuck-9: ignored
constexpr Ir kCombined{110, 20, 35, 40, 50, 60, 70, 81};         // CombineIr(kHardware, kOwnVirtual)

using Observed = testing::Observer;
using testing::Collect;

// The ground station (trial writer, status and telemetry readers) and the
// sim world (sim/virtual_ir writer) of a mixed trial, on one participant.
struct MixedStation {
  MixedStation(const std::string& vendor, int domain)
      : participant(testing::JoinAsTest(dds::ParseVendor(vendor), domain, "agent_mixed_e2e_test")),
        status(*participant, Collect(o, &Observed::status)),
        telemetry(*participant, Collect(o, &Observed::telemetry)),
        trial(*participant),
        virtual_ir(*participant) {}
  ~MixedStation() { StopVirtualIr(); }

  bool WaitMatched(std::chrono::milliseconds timeout) {
    return common::testing::PollUntil(
        [&] { return telemetry.MatchedWriters() >= 1 && trial.MatchedReaders() >= 1 && virtual_ir.MatchedReaders() >= 1; },
        timeout);
  }
  // Publishes, every 10 ms like the sim's tick, the virtual IR for the
  // agent's robot and for another robot.
  void StartVirtualIr() {
    publishing = true;
    publisher = std::thread([this] {
      wire::VirtualProximity own, other;
      own.robot_id = "epuck-11";
      own.ir = kOwnVirtual;
      other.robot_id = "epuck-9";
      other.ir = kOtherVirtual;
      while (publishing) {
        own.t_ns += 10'000'000;
        other.t_ns = own.t_ns;
        virtual_ir.Write(other);
        virtual_ir.Write(own);
        std::this_thread::sleep_for(10ms);
      }
    });
  }
  void StopVirtualIr() {
    publishing = false;
    if (publisher.joinable()) publisher.join();
  }
  size_t TelemetryCount() {
    std::lock_guard lock(o.mutex);
    return o.telemetry.size();
  }

  Observed o;
  std::unique_ptr<dds::Participant> participant;
  dds::Reader<wire::AgentStatus> status;
  dds::Reader<wire::Telemetry> telemetry;
  dds::Writer<wire::TrialCommand> trial;
  dds::Writer<wire::VirtualProximity> virtual_ir;
  std::atomic<bool> publishing{false};
  std::thread publisher;
};


class MixedTrialEndToEnd : public ::testing::TestWithParam<Pairing> {};

TEST_P(MixedTrialEndToEnd, TelemetryIrIsHardwarePlusOwnVirtualIr) {
  const Pairing p = GetParam();
  TempDir dir;
  const fs::path script = dir.path() / "constant_ir.txt";
  {
    std::ofstream out(script);
    out << "frame 1 10 20 30 40 50 60 70 80   # below the threshold: the robot just walks\nend hold\n";
  }
  MixedStation station(p.test_vendor, p.domain);
  Observed& o = station.o;
  const pid_t agent = Spawn({ROBOT_AGENT_EXE, "--id", "epuck-11", "--body", "replay", "--replay", script.string(),
                             "--dds", p.agent_vendor, "--domain", std::to_string(p.domain), "--telemetry-hz", "50",
                             "--log-level", "warn"});
  ASSERT_GT(agent, 0);
  Reaper reaper{agent};

  ASSERT_TRUE(o.WaitFor([&] { return o.LastState(wire::AgentState::kIdle); }, 15s)) << "no IDLE status";
  ASSERT_TRUE(station.WaitMatched(10s)) << "the agent does not read sim/virtual_ir (or swarm/trial)";
  EXPECT_EQ(o.status.back().kind, wire::AgentKind::kReal);

  wire::TrialCommand start;
  start.trial_id = "mixed-" + std::to_string(p.domain);
  start.action = wire::TrialAction::kStart;
  start.seq = 1;
  start.seed = 7;
  start.robot_ids = {"epuck-9", "epuck-11"};
  ASSERT_TRUE(station.trial.Write(start));
  ASSERT_TRUE(o.WaitFor([&] { return o.LastState(wire::AgentState::kRunning); }, 10s));
  // Before any virtual IR: the hardware's.
  ASSERT_TRUE(o.WaitFor([&] { return !o.telemetry.empty(); }, 10s));
  EXPECT_EQ(o.telemetry.front().ir, kHardware);

  station.StartVirtualIr();
  const size_t mixing_from = station.TelemetryCount();
  ASSERT_TRUE(o.WaitFor([&] { return !o.telemetry.empty() && o.telemetry.back().ir == kCombined; }, 10s))
      << "virtual IR never reached the telemetry";
  std::this_thread::sleep_for(1s);  // ~50 telemetry samples with the stream running
  station.StopVirtualIr();
  // The last virtual reading goes stale after 0.2 s on the agent's clock.
  std::this_thread::sleep_for(500ms);
  const size_t stale_from = station.TelemetryCount();
  ASSERT_TRUE(o.WaitFor([&] { return o.telemetry.size() >= stale_from + 20; }, 10s));

  {
    std::lock_guard lock(o.mutex);
    size_t combined = 0;
    for (size_t i = mixing_from; i < o.telemetry.size(); ++i) {
      const Ir& ir = o.telemetry[i].ir;
      // Never epuck-9's values: only this robot's or none (the first samples
      // of the stream may precede its first delivery).
      ASSERT_TRUE(ir == kCombined || ir == kHardware) << "tick " << o.telemetry[i].tick << " ir[0] " << ir[0];
      if (ir == kCombined) ++combined;
      if (i >= stale_from) {
        EXPECT_EQ(ir, kHardware) << "stale virtual IR still applied at tick " << o.telemetry[i].tick;
      }
    }
    EXPECT_GE(combined, 30u);  // most of the ~50 samples while the stream ran
  }

  wire::TrialCommand stop = start;
  stop.action = wire::TrialAction::kStop;
  stop.seq = 2;
  ASSERT_TRUE(station.trial.Write(stop));
  ASSERT_TRUE(o.WaitFor([&] { return o.LastState(wire::AgentState::kFinished); }, 10s));
  EXPECT_EQ(reaper.Terminate(10s), 0);
}

INSTANTIATE_TEST_SUITE_P(Vendors, MixedTrialEndToEnd,
                         ::testing::Values(Pairing{"cyclonedds", "fastdds", 130}, Pairing{"fastdds", "cyclonedds", 131}),
                         PairingName);

// ---------------------------------------------------------------------------
// epuck_calibrate_camera (the calibration tool: it reads image files, so it
// is not part of robot_agent), and the run flags.

TEST(AgentCli, CalibrateCameraHelpExitsZero) {
  TempDir dir;
  std::string out;
  EXPECT_EQ(RunToExit({EPUCK_CALIBRATE_CAMERA_EXE, "--help"}, dir.path() / "out.txt", &out), 0) << out;
  EXPECT_NE(out.find("--frames"), std::string::npos) << out;
  EXPECT_EQ(RunToExit({ROBOT_AGENT_EXE, "--help"}, dir.path() / "out.txt", &out), 0) << out;
  EXPECT_NE(out.find("--check-hardware"), std::string::npos) << out;
  EXPECT_NE(out.find("--body"), std::string::npos) << out;
}

TEST(AgentCli, CalibrateCameraWritesThresholdsFromSyntheticFrames) {
  TempDir dir;
  const fs::path frames = dir.path() / "frames";
  int n = 0;
  for (const camera::LabelledFrame& f : camera::StandardSet(1.0, 1, 500)) {  // 12 frames
    const char* sub = f.truth == wire::CameraClass::kRobot      ? "robot"
                      : f.truth == wire::CameraClass::kBoundary ? "boundary"
                                                                : "neither";
    fs::create_directories(frames / sub);
    ASSERT_TRUE(cv::imwrite((frames / sub / ("f" + std::to_string(n++) + ".png")).string(), f.bgr));
  }
  const fs::path yaml = dir.path() / "camera.yaml";
  std::string out;
  ASSERT_EQ(RunToExit({EPUCK_CALIBRATE_CAMERA_EXE, "--frames", frames.string(), "--out", yaml.string(),
                 "--log-level", "warn"},
                dir.path() / "out.txt", &out),
            0)
      << out;
  ASSERT_TRUE(fs::exists(yaml));
  const camera::CameraConfig loaded = camera::LoadCameraConfig(yaml.string());
  EXPECT_NO_THROW(camera::Validate(loaded));
  EXPECT_NE(loaded.classifier, camera::ClassifierConfig{});  // learnt, not the defaults

  // Bad input: exit 2 with the reason, no crash.
  EXPECT_EQ(RunToExit({EPUCK_CALIBRATE_CAMERA_EXE, "--frames", (dir.path() / "missing").string()},
                dir.path() / "out.txt", &out),
            2);
  EXPECT_NE(out.find("missing: not a folder"), std::string::npos) << out;
}

// robot_agent runs the agent: --id and --body are required (CLI11's RequiredError exit code, 106), bad values rejected.
TEST(AgentCli, RunFlagsWithoutSubcommandAreUnchanged) {
  TempDir dir;
  std::string out;
  EXPECT_EQ(RunToExit({ROBOT_AGENT_EXE, "--body", "replay"}, dir.path() / "out.txt", &out), 106) << out;
  EXPECT_NE(out.find("--id is required"), std::string::npos) << out;
  EXPECT_EQ(RunToExit({ROBOT_AGENT_EXE, "--id", "epuck-1"}, dir.path() / "out.txt", &out), 106) << out;
  EXPECT_NE(out.find("--body is required"), std::string::npos) << out;
  EXPECT_GT(RunToExit({ROBOT_AGENT_EXE, "--id", "epuck-1", "--body", "replay", "--no-such-flag"}, dir.path() / "out.txt"), 0);
}

}  // namespace
}  // namespace swarm::agent
