#include "sim_agents/batch.h"

#include <cmath>
#include <cstring>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "sim_agents/simulation.h"
#include "sim_agents/test_util.h"

namespace swarm::sim {
namespace {

SimSpec FiveRobots(double duration_s) {
  SimSpec spec;  // the Table 4-1 scene: 1.5 m x 1 m, default errors
  spec.duration_s = duration_s;
  testing::PlaceGrid(spec, 5, 0.3);
  return spec;
}

// FNV over the bytes of every double and integer of the streams.
struct Digest {
  uint64_t h = 0xCBF29CE484222325ull;
  void Add(const void* p, size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 0x100000001B3ull;
  }
  void Add(double v) { Add(&v, sizeof v); }
  void Add(int64_t v) { Add(&v, sizeof v); }
};

uint64_t RunDigest(const SimSpec& spec) {
  Digest d;
  BatchCallbacks cb;
  cb.on_truth = [&](const wire::MocapPose& m) {
    d.Add(m.x_m);
    d.Add(m.y_m);
    d.Add(m.qz);
    d.Add(static_cast<int64_t>(m.frame));
  };
  cb.on_telemetry = [&](const wire::Telemetry& t) {
    d.Add(t.pose.x_m);
    d.Add(t.pose.y_m);
    d.Add(t.t_ns);
    d.Add(t.ir.data(), sizeof(t.ir));
  };
  cb.on_event = [&](const wire::RobotEvent& e) {
    d.Add(static_cast<int64_t>(e.kind));
    d.Add(e.t_ns);
    d.Add(e.point_x_m);
  };
  RunBatch(spec, cb);
  return d.h;
}

TEST(Batch, EmitsWhatAgentsAndMocapEmit) {
  const SimSpec spec = FiveRobots(30.0);
  std::map<std::string, std::vector<wire::Telemetry>> telemetry;
  std::map<std::string, std::vector<wire::MocapPose>> mocap;
  std::map<std::string, std::vector<wire::RobotEvent>> events;
  BatchCallbacks cb;
  cb.on_truth = [&](const wire::MocapPose& m) { mocap[m.subject].push_back(m); };
  cb.on_telemetry = [&](const wire::Telemetry& t) { telemetry[t.robot_id].push_back(t); };
  cb.on_event = [&](const wire::RobotEvent& e) { events[e.robot_id].push_back(e); };
  const BatchResult r = RunBatch(spec, cb);
  EXPECT_EQ(r.ticks, 3000u);
  ASSERT_EQ(telemetry.size(), 5u);
  for (const RobotSpec& rs : spec.robots) {
    const auto& t = telemetry[rs.id];
    ASSERT_EQ(t.size(), 601u);  // the first tick, then 20 Hz for 30 s (as robot_agent)
    for (size_t k = 0; k < t.size(); ++k) {
      EXPECT_EQ(t[k].seq, k);
      EXPECT_EQ(t[k].trial_id, "batch");
      if (k > 0) {
        EXPECT_EQ(t[k].t_ns, static_cast<int64_t>(5 * k - 1) * kTickNs);  // controller ticks 5k
      }
    }
    const auto& m = mocap[rs.id];
    ASSERT_EQ(m.size(), 3000u);  // 100 Hz, frames 0 .. 2999
    EXPECT_EQ(m.front().frame, 0u);
    EXPECT_DOUBLE_EQ(m.front().x_m, rs.start_pose_W.x_m);
    EXPECT_EQ(m.back().t_ns, 2999 * kTickNs);
    const auto& e = events[rs.id];
    ASSERT_GE(e.size(), 2u);
    EXPECT_EQ(e.front().kind, wire::EventKind::kTrialStart);
    EXPECT_EQ(e.back().kind, wire::EventKind::kTrialStop);
    for (size_t k = 0; k < e.size(); ++k) EXPECT_EQ(e[k].seq, k);
    // The robot moved, and it believes it moved farther than it did.
    EXPECT_GT(t.back().odom_distance_m, 0.5);
  }
}

TEST(Batch, AgentsReportKindSimAndTheirStates) {
  std::vector<wire::AgentStatus> status;
  BatchCallbacks cb;
  cb.on_status = [&](const wire::AgentStatus& s) { status.push_back(s); };
  RunBatch(FiveRobots(1.0), cb);
  ASSERT_EQ(status.size(), 15u);  // IDLE, RUNNING, FINISHED per robot
  for (const auto& s : status) EXPECT_EQ(s.kind, wire::AgentKind::kSim);
  EXPECT_EQ(status[0].state, wire::AgentState::kIdle);
  EXPECT_EQ(status[5].state, wire::AgentState::kRunning);
  EXPECT_EQ(status[14].state, wire::AgentState::kFinished);
}

TEST(Batch, ShouldStopEndsEarly) {
  BatchCallbacks cb;
  cb.should_stop = [](uint64_t ticks) { return ticks >= 123; };
  EXPECT_EQ(RunBatch(FiveRobots(30.0), cb).ticks, 123u);
}

TEST(Batch, RejectsRemoteAndRealBodies) {
  SimSpec spec = FiveRobots(1.0);
  spec.robots[2].body = BodyKind::kRemote;
  try {
    RunBatch(spec);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("robots[2].body", 0), 0u) << e.what();
  }
}

TEST(Batch, SameSeedAndSpecGiveTheSameTrialBitForBit) {
  SimSpec spec = FiveRobots(60.0);
  spec.mocap.noise_xy_m = 0.001;
  spec.mocap.dropout_prob = 0.01;
  spec.mocap.occlusion_rate_hz = 0.1;
  const uint64_t a = RunDigest(spec);
  EXPECT_EQ(a, RunDigest(spec));
  spec.seed = 2;
  EXPECT_NE(a, RunDigest(spec));
}

TEST(Batch, MocapNoiseDropoutAndOcclusion) {
  SimSpec spec = FiveRobots(60.0);
  spec.mocap.rate_hz = 50;
  spec.mocap.dropout_prob = 0.1;
  spec.mocap.occlusion_rate_hz = 0.2;
  spec.mocap.occlusion_mean_s = 0.5;
  size_t frames = 0, occluded = 0;
  BatchCallbacks cb;
  cb.on_truth = [&](const wire::MocapPose& m) {
    ++frames;
    occluded += m.occluded;
  };
  RunBatch(spec, cb);
  const double sent = 5 * 3000;  // 50 Hz x 60 s x 5 subjects
  EXPECT_NEAR(frames / sent, 0.9, 4 * std::sqrt(0.09 / sent));
  // About rate x mean = 10 % of the time occluded (loose: episodes are few).
  EXPECT_GT(occluded / double(frames), 0.04);
  EXPECT_LT(occluded / double(frames), 0.2);
}

// The acceptance run: 20 robots, 10 minutes, every tick checked;
// once with the thesis's IR threshold, once nearly blind (threshold 4095:
// an obstacle is sensed only at contact), so bodies really push each other
// and the walls.
void CheckNoInterpenetration(uint16_t ir_threshold, bool expect_contacts) {
  SimSpec spec;
  spec.duration_s = 600.0;
  spec.controller.ir_threshold = ir_threshold;
  testing::PlaceGrid(spec, 20, 0.25);
  Simulation sim(spec, SimIdentity{}, nullptr, nullptr);
  sim.HandleCommand(BatchCommand(spec, wire::TrialAction::kStart));
  const World& w = sim.world();
  const double r = spec.robot_radius_m;
  double min_pair = 1e9, min_wall = 1e9;
  uint64_t blocked = 0;
  for (int t = 0; t < 60000; ++t) {
    sim.Tick();
    for (size_t i = 0; i < w.size(); ++i) {
      const wire::Pose2D p = w.pose(i);
      min_wall = std::min(min_wall, w.arena().WallDistance({p.x_m, p.y_m}));
      for (size_t j = i + 1; j < w.size(); ++j) {
        const wire::Pose2D q = w.pose(j);
        min_pair = std::min(min_pair, std::hypot(p.x_m - q.x_m, p.y_m - q.y_m));
      }
    }
  }
  for (size_t i = 0; i < w.size(); ++i) blocked += w.blocked_ticks(i);
  EXPECT_GE(min_pair, 2 * r);
  EXPECT_GE(min_wall, r);
  if (expect_contacts) {
    // Contacts did happen (the check is not vacuous).
    EXPECT_LT(min_pair, 2 * r + 1e-4);
    EXPECT_LT(min_wall, r + 1e-4);
    EXPECT_GT(blocked, 1000u);
  }
}

TEST(Batch, NoInterpenetrationTwentyRobotsTenMinutes) { CheckNoInterpenetration(200, false); }
TEST(Batch, NoInterpenetrationTwentyBlindRobotsTenMinutes) { CheckNoInterpenetration(4095, true); }

}  // namespace
}  // namespace swarm::sim
