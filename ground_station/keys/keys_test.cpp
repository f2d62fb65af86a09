// keys_test: a lab's keys (keys.h), and secured participants on loopback
// with them, each vendor alone and across vendors. DDS domains 140-150
// belong to these tests.
#include "ground_station/keys/keys.h"

#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "swarm_dds/dds_test_util.h"
#include "swarm_dds/participant.h"
#include "swarm_dds/security.h"

namespace swarm::keys {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using dds::Participant;
using dds::Vendor;
using dds::testing::Collector;
using Clock = std::chrono::steady_clock;

// A lab (keys init) with the identities the tests use, made once.
class Lab {
 public:
  explicit Lab(const LabOptions& options = {}) {
    char tmpl[] = "/tmp/swarm_keys_test_XXXXXX";
    root_ = mkdtemp(tmpl);
    dir_ = (fs::path(root_) / "lab").string();
    InitLab(dir_, options);
  }
  ~Lab() { fs::remove_all(root_); }
  Lab(const Lab&) = delete;
  Lab& operator=(const Lab&) = delete;

  std::string Add(const std::string& name, Role role, IdentityOptions options = {}) {
    options.role = role;
    return AddIdentity(dir_, name, options);
  }
  const std::string& dir() const { return dir_; }

 private:
  std::string root_;
  std::string dir_;
};

std::unique_ptr<Participant> Join(Vendor vendor, int domain, const std::string& security_dir, const char* name) {
  dds::ParticipantOptions options;
  options.vendor = vendor;
  options.domain_id = domain;
  options.name = name;
  options.security_dir = security_dir;
  return Participant::Create(options);
}

// --- keys alone ----------------------------------------------------------------------

TEST(Keys, InitAddListRevoke) {
  Lab lab;
  const std::string r1 = lab.Add("r1", Role::kRobot);
  lab.Add("gs", Role::kGroundStation);
  for (const char* f : {"identity_ca.pem", "cert.pem", "key.pem", "permissions_ca.pem", "governance.p7s",
                        "permissions.p7s", "partition"}) {
    EXPECT_TRUE(fs::exists(fs::path(r1) / f)) << f;
  }
  const dds::SecurityIdentity id = dds::LoadSecurityIdentity(r1);
  EXPECT_EQ(id.partition, "swarm.robot.r1");
  EXPECT_EQ(id.subject, "CN=r1");
  std::vector<IdentityInfo> list = ListIdentities(lab.dir());
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].name, "gs");
  EXPECT_EQ(list[0].role, "ground-station");
  EXPECT_EQ(list[1].name, "r1");
  EXPECT_FALSE(list[1].revoked);
  EXPECT_TRUE(HasValidIdentity(lab.dir(), "r1"));

  RevokeIdentity(lab.dir(), "r1");
  list = ListIdentities(lab.dir());
  EXPECT_TRUE(list[1].revoked);
  EXPECT_FALSE(HasValidIdentity(lab.dir(), "r1"));
  EXPECT_THROW(dds::LoadSecurityIdentity(r1), std::runtime_error);  // no private key any more
  EXPECT_THROW(InitLab(lab.dir(), {}), std::runtime_error);          // one lab per folder
  EXPECT_THROW(lab.Add("../x", Role::kRobot), std::invalid_argument);
  EXPECT_THROW(ParseRole("pilot"), std::invalid_argument);
}

TEST(Keys, PermissionsNameTheRobotsOwnPartitionAndTopics) {
  Lab lab;
  const std::string r1 = lab.Add("r1", Role::kRobot);
  std::ifstream in(fs::path(r1) / "permissions.xml");
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(xml.find("<partition>swarm.robot.r1</partition>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<topic>swarm/telemetry</topic>"), std::string::npos);
  EXPECT_EQ(xml.find("<topic>swarm/trial</topic>"), std::string::npos);
  EXPECT_EQ(xml.find("<topic>mocap/pose</topic>"), std::string::npos);
  EXPECT_NE(xml.find("<subject_name>CN=r1</subject_name>"), std::string::npos);
}

TEST(Keys, ExpiredAndForeignCertificatesAreRefusedWithTheReason) {
  Lab lab;
  const int64_t now = static_cast<int64_t>(std::time(nullptr));
  IdentityOptions old;
  old.not_before_unix_s = now - 10 * 86400;
  old.not_after_unix_s = now - 86400;
  const std::string expired = lab.Add("old", Role::kRobot, old);
  try {
    dds::LoadSecurityIdentity(expired);
    FAIL() << "an expired certificate was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("expired"), std::string::npos) << e.what();
  }
  // A certificate of another lab beside this lab's CA.
  Lab other;
  const std::string foreign = other.Add("r9", Role::kRobot);
  const std::string mixed = lab.Add("r9", Role::kRobot);
  fs::copy_file(fs::path(foreign) / "cert.pem", fs::path(mixed) / "cert.pem", fs::copy_options::overwrite_existing);
  fs::copy_file(fs::path(foreign) / "key.pem", fs::path(mixed) / "key.pem", fs::copy_options::overwrite_existing);
  try {
    dds::LoadSecurityIdentity(mixed);
    FAIL() << "a certificate of another CA was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not issued by the identity CA"), std::string::npos) << e.what();
  }
  // A certificate file that holds no PEM certificate is named.
  const std::string broken = lab.Add("r8", Role::kRobot);
  std::ofstream(fs::path(broken) / "cert.pem", std::ios::trunc) << "not a certificate\n";
  try {
    dds::LoadSecurityIdentity(broken);
    FAIL() << "a broken certificate file was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cert.pem is not a PEM certificate ("), std::string::npos) << e.what();
  }
  EXPECT_THROW(dds::LoadSecurityIdentity(lab.dir() + "/nobody"), std::runtime_error);
}

TEST(Keys, WriterMayClaimOnlyItsOwnRobotId) {
  EXPECT_TRUE(dds::WriterMayClaim("swarm.robot.r1", "r1"));
  EXPECT_FALSE(dds::WriterMayClaim("swarm.robot.r1", "r2"));
  EXPECT_FALSE(dds::WriterMayClaim("swarm.robot.r1", "r10"));
  EXPECT_TRUE(dds::WriterMayClaim("swarm.sim.sim", "r2"));
  EXPECT_TRUE(dds::WriterMayClaim("", "r2"));
}

// --- secured participants, one vendor ---------------------------------------------------

// A keys_test_peer process; its stdout goes to a file. Killed (SIGKILL) and
// reaped with a deadline when it goes out of scope.
class Peer {
 public:
  Peer(const std::string& out_file, std::vector<std::string> args) : out_(out_file) {
    args.insert(args.begin(), SWARM_KEYS_PEER_EXE);
    pid_ = fork();
    if (pid_ == 0) {
      const int fd = open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
  }
  ~Peer() {
    if (pid_ > 0 && exit_code_ < 0) kill(pid_, SIGKILL);
    Wait(5s);
  }
  Peer(const Peer&) = delete;
  Peer& operator=(const Peer&) = delete;

  // The exit code once it exited within `timeout`, else -1.
  int Wait(std::chrono::milliseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    while (exit_code_ < 0 && pid_ > 0) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        break;
      }
      if (Clock::now() >= deadline) break;
      std::this_thread::sleep_for(20ms);
    }
    return exit_code_;
  }
  std::string Output() const {
    std::ifstream in(out_);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  // Waits until the output holds `text` (or the deadline).
  bool WaitFor(const std::string& text, std::chrono::milliseconds timeout = 20s) {
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline) {
      if (Output().find(text) != std::string::npos) return true;
      std::this_thread::sleep_for(50ms);
    }
    return false;
  }

 private:
  std::string out_;
  pid_t pid_ = -1;
  int exit_code_ = -1;
};

// The in-process participant of each test is the lab's observer "watcher";
// every other participant is a peer process (keys_test_peer.cpp says why).
class Secured : public ::testing::TestWithParam<Vendor> {
 protected:
  static void SetUpTestSuite() {
    lab_ = new Lab();
    lab_->Add("gs", Role::kGroundStation);
    lab_->Add("r1", Role::kRobot);
    lab_->Add("r2", Role::kRobot);
    lab_->Add("watcher", Role::kObserver);
    other_ = new Lab();
    other_->Add("r1", Role::kRobot);
    other_->Add("watcher", Role::kObserver);
  }
  static void TearDownTestSuite() {
    delete lab_;
    delete other_;
  }
  void SetUp() override {
    char tmpl[] = "/tmp/swarm_keys_peer_XXXXXX";
    out_dir_ = mkdtemp(tmpl);
  }
  void TearDown() override { fs::remove_all(out_dir_); }

  static std::string Id(const char* name) { return lab_->dir() + "/" + name; }
  int Domain(int offset) const { return 140 + offset + (GetParam() == Vendor::kCycloneDds ? 5 : 0); }
  virtual std::string VendorName() const { return std::string(dds::VendorName(GetParam())); }

  // A peer on `domain` as `security` (empty: unsecured) with `args` (a
  // later --vendor in `args` wins).
  std::unique_ptr<Peer> Start(const char* name, int domain, const std::string& security,
                              std::vector<std::string> args) {
    std::vector<std::string> all = {"--vendor", VendorName(), "--domain", std::to_string(domain), "--lifetime-s",
                                    "40"};
    if (!security.empty()) {
      all.push_back("--security");
      all.push_back(security);
    }
    all.insert(all.end(), args.begin(), args.end());
    return std::make_unique<Peer>(out_dir_ + "/" + name + ".out", all);
  }

  static Lab* lab_;
  static Lab* other_;
  std::string out_dir_;
};
Lab* Secured::lab_ = nullptr;
Lab* Secured::other_ = nullptr;

// Markers (trial ids) of the telemetry `collector` got.
std::vector<std::string> Markers(Collector<wire::Telemetry>& collector) {
  std::vector<std::string> out;
  for (const wire::Telemetry& t : collector.samples()) {
    if (std::find(out.begin(), out.end(), t.trial_id) == out.end()) out.push_back(t.trial_id);
  }
  return out;
}

bool Got(Collector<wire::Telemetry>& collector, const std::string& marker, std::chrono::milliseconds timeout = 20s) {
  return collector.WaitUntil(
      [&] {
        for (const wire::Telemetry& t : collector.samples_locked()) {
          if (t.trial_id == marker) return true;
        }
        return false;
      },
      timeout);
}

TEST_P(Secured, TelemetryAndCommandsFlowBetweenTheLabsParticipants) {
  auto watcher = Join(GetParam(), Domain(0), Id("watcher"), "watcher");
  Collector<wire::Telemetry> telemetry(*watcher);
  Collector<wire::TrialCommand> commands(*watcher);
  auto robot = Start("r1", Domain(0), Id("r1"), {"--role", "write", "--robot-id", "r1", "--marker", "from-r1"});
  auto gs = Start("gs", Domain(0), Id("gs"), {"--role", "command", "--marker", "trial-1"});
  EXPECT_TRUE(Got(telemetry, "from-r1")) << "no telemetry from r1: " << robot->Output();
  EXPECT_TRUE(commands.WaitForSamples(1, 20s)) << "no TrialCommand from the ground station: " << gs->Output();
  if (!commands.samples().empty()) {
    EXPECT_EQ(commands.samples().front().trial_id, "trial-1");
  }
}

TEST_P(Secured, UnauthenticatedAndForeignParticipantsSeeNothingAndAreNotHeard) {
  auto watcher = Join(GetParam(), Domain(1), Id("watcher"), "watcher");
  Collector<wire::Telemetry> telemetry(*watcher);
  auto robot = Start("r1", Domain(1), Id("r1"), {"--role", "write", "--robot-id", "r1", "--marker", "lab"});
  auto plain = Start("plain", Domain(1), "", {"--role", "write", "--robot-id", "r1", "--marker", "plain"});
  auto foreign = Start("foreign", Domain(1), other_->dir() + "/r1",
                       {"--role", "write", "--robot-id", "r1", "--marker", "foreign"});
  auto plain_reader = Start("plain_reader", Domain(1), "", {"--role", "read"});
  auto foreign_reader = Start("foreign_reader", Domain(1), other_->dir() + "/watcher", {"--role", "read"});
  // The lab's own pair works, so the silence below is not a dead network.
  ASSERT_TRUE(Got(telemetry, "lab")) << robot->Output();
  ASSERT_TRUE(plain->WaitFor("ready") && foreign->WaitFor("ready")) << plain->Output() << foreign->Output();
  std::this_thread::sleep_for(4s);  // time to discover, match and deliver, if they could
  EXPECT_EQ(Markers(telemetry), std::vector<std::string>{"lab"}) << "the lab heard a participant outside it";
  // Each outsider reader hears its own kind (so it works), never the lab.
  EXPECT_TRUE(plain_reader->WaitFor("got r1 plain")) << plain_reader->Output();
  EXPECT_TRUE(foreign_reader->WaitFor("got r1 foreign")) << foreign_reader->Output();
  EXPECT_EQ(plain_reader->Output().find("got r1 lab"), std::string::npos) << "an unauthenticated reader read the lab";
  EXPECT_EQ(foreign_reader->Output().find("got r1 lab"), std::string::npos) << "another CA's reader read the lab";
}

TEST_P(Secured, ARobotCannotSpeakForAnotherRobotNorCommandTheTrial) {
  auto watcher = Join(GetParam(), Domain(2), Id("watcher"), "watcher");
  Collector<wire::Telemetry> telemetry(*watcher);
  auto own = Start("r2", Domain(2), Id("r2"), {"--role", "write", "--robot-id", "r2", "--marker", "r2-own"});
  auto forged = Start("r2_as_r1", Domain(2), Id("r2"), {"--role", "write", "--robot-id", "r1", "--marker", "forged"});
  ASSERT_TRUE(Got(telemetry, "r2-own")) << own->Output();
  ASSERT_TRUE(forged->WaitFor("ready")) << forged->Output();
  std::this_thread::sleep_for(3s);
  EXPECT_EQ(Markers(telemetry), std::vector<std::string>{"r2-own"}) << "r2 published telemetry as r1";
  // A robot's permissions do not include swarm/trial: its writer is refused.
  auto command = Start("r2_command", Domain(2), Id("r2"), {"--role", "command"});
  EXPECT_EQ(command->Wait(20s), 3) << command->Output();
  EXPECT_NE(command->Output().find("writer refused"), std::string::npos) << command->Output();
}

TEST_P(Secured, AnObserverCannotWrite) {
  auto peer = Start("watcher_writes", Domain(3), Id("watcher"), {"--role", "write"});
  EXPECT_EQ(peer->Wait(20s), 3) << peer->Output();
}

TEST_P(Secured, ARobotWritingInAnotherRobotsPartitionIsRefused) {
  // r2's folder edited to claim r1's partition: its permissions (signed) say r2.
  Lab lab;
  const std::string r2 = lab.Add("r2", Role::kRobot);
  std::ofstream(fs::path(r2) / "partition") << "swarm.robot.r1\n";
  auto peer = Start("r2_tampered", Domain(4), r2, {"--role", "write", "--robot-id", "r1"});
  EXPECT_EQ(peer->Wait(20s), 3) << peer->Output();
}

TEST_P(Secured, AnExpiredCertificateIsRefused) {
  Lab lab;
  IdentityOptions old;
  const int64_t now = static_cast<int64_t>(std::time(nullptr));
  old.not_before_unix_s = now - 10 * 86400;
  old.not_after_unix_s = now - 86400;
  const std::string dir = lab.Add("old", Role::kRobot, old);
  try {
    Join(GetParam(), Domain(4), dir, "old");
    FAIL() << "a participant started with an expired certificate";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("expired"), std::string::npos) << e.what();
  }
}

// The peers' vendors are given per peer.
class CrossVendor : public Secured {
 protected:
  std::string VendorName() const override { return "fastdds"; }
};

// Across vendors, secured discovery works only when Cyclone sends the
// handshake request: Cyclone 0.10 cannot read the DH public key in Fast DDS
// 2.9's request ("Begin handshake reply failed: Failed to convert octet
// sequence to ASN1 integer", retried every second) and never replies. Who
// sends the request follows from the two participants' GUIDs, whose leading
// bits are a hash of each certificate's subject (DDS Security 9.3.3), so for
// a given pair of identities and vendors it always works or never: here a
// Cyclone "r1" and a Fast DDS "gs" do, a Fast DDS "r1" and a Cyclone "gs" do
// not (seen in every run; about half of all pairs fail). If a vendor fixes
// this, the second half fails: then update swarm_dds/README.md.
TEST_F(CrossVendor, WorksOnlyWhenCycloneStartsTheHandshake) {
  const int domain = 150;  // the two halves run one after the other
  auto ok_reader = Start("fast_gs", domain, Id("gs"), {"--role", "read", "--vendor", "fastdds"});
  auto ok_writer = Start("cyclone_r1", domain, Id("r1"),
                         {"--role", "write", "--robot-id", "r1", "--marker", "cyclone-r1", "--vendor", "cyclonedds"});
  EXPECT_TRUE(ok_reader->WaitFor("got r1 cyclone-r1", 30s)) << ok_reader->Output() << ok_writer->Output();
  ok_reader.reset();
  ok_writer.reset();

  auto bad_reader = Start("cyclone_gs", domain, Id("gs"), {"--role", "read", "--vendor", "cyclonedds"});
  auto bad_writer = Start("fast_r1", domain, Id("r1"),
                          {"--role", "write", "--robot-id", "r1", "--marker", "fast-r1", "--vendor", "fastdds"});
  EXPECT_TRUE(bad_reader->WaitFor("Begin handshake reply failed", 30s)) << bad_reader->Output();
  std::this_thread::sleep_for(3s);
  EXPECT_EQ(bad_reader->Output().find("got r1 fast-r1"), std::string::npos)
      << "a Fast DDS-initiated handshake now completes with Cyclone: update swarm_dds/README.md";
}

INSTANTIATE_TEST_SUITE_P(Vendors, Secured, ::testing::Values(Vendor::kFastDds, Vendor::kCycloneDds),
                         [](const auto& info) { return std::string(dds::VendorName(info.param)); });

}  // namespace
}  // namespace swarm::keys
