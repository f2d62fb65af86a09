#include "analysis/synthetic_trial.h"

#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace swarm::analysis {

namespace {

// The generator's state: the options, the two random streams and the data
// made so far. Motion draws from `rng`; latency, occlusion and
// misclassification from `noise_rng`, so changing a noise option leaves the
// motion unchanged.
struct Generator {
  explicit Generator(const SyntheticTrialOptions& options)
      : o(options), rng(options.seed), noise_rng(options.seed ^ 0x9e3779b97f4a7c15ULL) {}

  // The recorder's receive time of a sample made at trial time tau_ns.
  int64_t Recv(int64_t tau_ns) {
    const double lat = static_cast<double>(o.latency_ns) * (1.0 + 2.0 * uni(noise_rng));
    return o.recorder_start_ns + static_cast<int64_t>(static_cast<double>(tau_ns) / o.speed_factor) +
           static_cast<int64_t>(lat);
  }

  const SyntheticTrialOptions& o;
  std::mt19937_64 rng;
  std::mt19937_64 noise_rng;
  std::uniform_real_distribution<double> uni{0.0, 1.0};
  std::normal_distribution<double> gauss{0.0, 1.0};
  TrialData data;
};

// One robot's state along its walk: its pose (mocap frame), its start pose
// (the odom frame's origin) and its counters.
struct Walker {
  AgentInfo agent;
  double x = 0.0, y = 0.0, yaw = 0.0;
  double x0 = 0.0, y0 = 0.0, yaw0 = 0.0, c0 = 1.0, s0 = 0.0;
  int64_t robot_skew_ns = 0;
  uint32_t odom_seq = 0, event_seq = 0;
  uint64_t frame = 0;
};

Walker StartWalker(Generator& g, int k) {
  const SyntheticTrialOptions& o = g.o;
  const double r = o.robot_radius_m;
  Walker w;
  const std::string id = "epuck" + std::to_string(k + 1);
  w.agent.robot_id = id;
  w.agent.kind = o.shared_clock ? wire::AgentKind::kSim : wire::AgentKind::kReal;
  w.agent.dds_vendor = "fastdds";
  w.agent.mocap_subject = "subj_" + id;
  w.x = r + (o.arena_x_m - 2 * r) * (0.1 + 0.8 * g.uni(g.rng));
  w.y = r + (o.arena_y_m - 2 * r) * (0.1 + 0.8 * g.uni(g.rng));
  w.yaw = 2 * std::numbers::pi * g.uni(g.rng);
  w.x0 = w.x, w.y0 = w.y, w.yaw0 = w.yaw;
  w.c0 = std::cos(w.yaw0), w.s0 = std::sin(w.yaw0);
  w.robot_skew_ns = o.shared_clock ? 0 : k * o.robot_start_skew_ns;
  return w;
}

void AddTruth(Generator& g, Walker& w, int64_t tau_ns) {
  const SyntheticTrialOptions& o = g.o;
  TruthSample t;
  t.subject = w.agent.mocap_subject;
  t.frame = w.frame++;
  t.t_ns = o.shared_clock ? tau_ns : o.mocap_epoch_ns + tau_ns;
  t.recv_ns = g.Recv(tau_ns);
  t.x_m = w.x;
  t.y_m = w.y;
  t.z_m = 0.02;
  t.yaw_rad = std::remainder(w.yaw, 2 * std::numbers::pi);
  t.occluded = o.occluded_fraction > 0.0 && g.uni(g.noise_rng) < o.occluded_fraction;
  if (t.occluded) t.x_m = t.y_m = t.yaw_rad = 0.0;
  g.data.truth.push_back(std::move(t));
}

// Dead reckoning: the truth in the robot's start frame, scaled per axis.
void AddOdometry(Generator& g, Walker& w, int64_t tau_ns) {
  const double dx = w.x - w.x0, dy = w.y - w.y0;
  OdomSample s;
  s.robot_id = w.agent.robot_id;
  s.seq = w.odom_seq++;
  s.t_ns = tau_ns - w.robot_skew_ns;
  s.recv_ns = g.Recv(tau_ns);
  s.x_m = g.o.odom_scale_x * (w.c0 * dx + w.s0 * dy);
  s.y_m = g.o.odom_scale_y * (-w.s0 * dx + w.c0 * dy);
  s.yaw_rad = std::remainder(w.yaw - w.yaw0, 2 * std::numbers::pi);
  s.fsm_state = wire::FsmState::kMoving;
  g.data.odom.push_back(std::move(s));
}

// A wall contact: the confirmed obstacle and its camera result (BOUNDARY,
// or ROBOT for a misclassified one), then a random heading back inside.
void WallContact(Generator& g, Walker& w, int64_t tau_ns) {
  const SyntheticTrialOptions& o = g.o;
  const bool robot_class = g.uni(g.noise_rng) < o.misclassify_fraction;
  for (wire::EventKind kind : {wire::EventKind::kObstacleConfirmed, wire::EventKind::kCameraResult}) {
    EventSample e;
    e.robot_id = w.agent.robot_id;
    e.seq = w.event_seq++;
    e.t_ns = tau_ns - w.robot_skew_ns;
    e.recv_ns = g.Recv(tau_ns);
    e.kind = kind;
    e.obstacle_kind = robot_class ? wire::ObstacleKind::kRobot : wire::ObstacleKind::kBoundary;
    e.camera_class = robot_class ? wire::CameraClass::kRobot : wire::CameraClass::kNone;
    g.data.events.push_back(std::move(e));
  }
  const double cx = o.arena_x_m / 2 - w.x, cy = o.arena_y_m / 2 - w.y;
  w.yaw = std::atan2(cy, cx) + (g.uni(g.rng) - 0.5) * std::numbers::pi * 0.9;
}

}  // namespace

TrialData MakeSyntheticTrial(const SyntheticTrialOptions& o) {
  Generator g(o);
  g.data.arena = ArenaPolygon::Rectangle(0.0, 0.0, o.arena_x_m, o.arena_y_m);
  g.data.start_recv_ns = o.recorder_start_ns;
  const double dt_s = 0.001;  // integration step
  const auto steps = static_cast<int64_t>(o.duration_s / dt_s);
  const auto mocap_every = static_cast<int64_t>(std::llround(1.0 / (o.mocap_hz * dt_s)));
  const auto telemetry_every = static_cast<int64_t>(std::llround(1.0 / (o.telemetry_hz * dt_s)));
  const double r = o.robot_radius_m;
  g.data.truth.reserve(static_cast<size_t>(o.robots) * static_cast<size_t>(steps / mocap_every + 1));
  g.data.odom.reserve(static_cast<size_t>(o.robots) * static_cast<size_t>(steps / telemetry_every + 1));
  for (int k = 0; k < o.robots; ++k) {
    Walker w = StartWalker(g, k);
    g.data.agents.push_back(w.agent);
    for (int64_t i = 0; i <= steps; ++i) {
      const int64_t tau_ns = i * 1'000'000;
      if (i % mocap_every == 0) AddTruth(g, w, tau_ns);
      if (i % telemetry_every == 0) AddOdometry(g, w, tau_ns);
      // Correlated random walk, bouncing off the walls.
      w.yaw += 0.05 * g.gauss(g.rng);
      const double nx = w.x + o.speed_m_s * dt_s * std::cos(w.yaw);
      const double ny = w.y + o.speed_m_s * dt_s * std::sin(w.yaw);
      if (nx < r || nx > o.arena_x_m - r || ny < r || ny > o.arena_y_m - r) {
        WallContact(g, w, tau_ns);
        continue;
      }
      w.x = nx;
      w.y = ny;
    }
  }
  return std::move(g.data);
}

}  // namespace swarm::analysis
