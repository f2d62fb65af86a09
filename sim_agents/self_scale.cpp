#include "sim_agents/self_scale.h"

#include <cmath>
#include <map>
#include <string>

#include "analysis/alignment.h"
#include "analysis/pose_track.h"
#include "sim_agents/batch.h"

namespace swarm::sim {

std::vector<SelfScale> MeasureSelfScale(const SimSpec& spec) {
  std::map<std::string, analysis::PoseTrack> odom, truth;
  BatchCallbacks cb;
  cb.on_truth = [&](const wire::MocapPose& m) {
    if (m.occluded) return;
    truth[m.subject].Add({m.t_ns, m.x_m, m.y_m, 2.0 * std::atan2(m.qz, m.qw)});
  };
  cb.on_telemetry = [&](const wire::Telemetry& t) {
    odom[t.robot_id].Add({t.t_ns, t.pose.x_m, t.pose.y_m, t.pose.yaw_rad});
  };
  RunBatch(spec, cb);
  std::vector<SelfScale> out;
  for (const RobotSpec& r : spec.robots) {
    analysis::PoseTrack& o = odom[r.id];
    analysis::PoseTrack& t = truth[r.mocap_subject.empty() ? r.id : r.mocap_subject];
    o.Sort();
    t.Sort();
    const analysis::RobotAlignment a = analysis::AlignRobot(r.id, o, t, analysis::AlignmentOptions{});
    SelfScale s;
    s.ok = a.status == analysis::AlignmentStatus::kOk && a.scale && a.extent_ratio_x && a.extent_ratio_y;
    if (s.ok) {
      s.scale = *a.scale;
      s.extent_ratio_x = *a.extent_ratio_x;
      s.extent_ratio_y = *a.extent_ratio_y;
      s.ate_rmse_m = a.ate_rmse_m.value_or(0.0);
    }
    out.push_back(s);
  }
  return out;
}

SimSpec Table43Spec(int robots, uint64_t seed, double duration_s) {
  SimSpec spec;
  spec.arena.width_m = 0.75;
  spec.arena.height_m = 1.0;
  spec.seed = seed;
  spec.duration_s = duration_s;
  // Start poses spread over the arena, clear of walls and of each other.
  const double xs[5] = {0.2, 0.55, 0.2, 0.55, 0.375};
  const double ys[5] = {0.2, 0.2, 0.8, 0.8, 0.5};
  for (int i = 0; i < robots && i < 5; ++i) {
    RobotSpec r;
    r.id = "epuck-" + std::to_string(i + 1);
    r.start_pose_W = {xs[i], ys[i], 0.9 * i};
    spec.robots.push_back(r);
  }
  return spec;
}

}  // namespace swarm::sim
