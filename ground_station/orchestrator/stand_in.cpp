#include "ground_station/orchestrator/stand_in.h"

#include <algorithm>
#include <cmath>

#include "ground_station/orchestrator/resume_state.h"
#include "common/json_writer.h"
#include "robot_agent/controller/controller.h"

namespace swarm::orchestrator {

namespace {

std::string Detail(const StandInRequest& r, const sim::StandIn& s, int64_t t0_ns) {
  json::JsonWriter w;
  w.BeginObject();
  w.Field("from", r.from_kind);
  w.Field("to", "SIM");
  w.Field("reason", r.body_left ? "agent lost" : "sim_agents died");
  w.Field("subject_before", r.subject);
  w.Field("subject_after", s.mocap_subject);
  w.IntField("t_ns", t0_ns);
  w.Key("seed").String(std::to_string(s.seed));  // 64 bits: a string, as JSON numbers are doubles
  w.Key("pose_W").BeginArray().Number(s.pose_W.x_m).Number(s.pose_W.y_m).Number(s.pose_W.yaw_rad).EndArray();
  const wire::Pose2D& pose_odom = s.controller.pose_odom;
  w.Key("pose_odom").BeginArray().Number(pose_odom.x_m).Number(pose_odom.y_m).Number(pose_odom.yaw_rad).EndArray();
  w.IntField("memory", static_cast<int64_t>(s.controller.memory.size()));
  w.EndObject();
  return w.Take();
}

}  // namespace

HandoverPlan PlanHandover(log::LogReader& reader, const std::string& trial_id,
                          const std::vector<StandInRequest>& requests, const wire::ControllerParams& params,
                          uint64_t trial_seed, uint32_t handover_index, int64_t now_recv_ns, double speed) {
  HandoverPlan plan;
  plan.handover.trial_id = trial_id;
  const int64_t memory_ticks = controller::Controller(params, 0).collision_memory().memory_ticks();
  std::vector<int64_t> t_ns;
  std::vector<const StandInRequest*> taken;
  for (const StandInRequest& r : requests) {
    const log::RobotHistory h = reader.ReadRobotHistory(r.robot_id, r.subject);
    const std::optional<ResumeState> state = ResumeFromLog(h.events, h.last_odom, memory_ticks);
    if (!state) {
      plan.problems.push_back(r.robot_id + ": no telemetry in the log, nothing to go on from");
      continue;
    }
    if (!h.last_truth) {
      plan.problems.push_back(r.robot_id + ": no valid truth pose of subject '" + r.subject + "' in the log");
      continue;
    }
    sim::StandIn s;
    s.robot_id = r.robot_id;
    s.mocap_subject = r.body_left ? sim::StandInSubject(r.slot_subject) : r.subject;
    s.replaced_subject = r.body_left ? r.subject : "";
    s.pose_W = {h.last_truth->x_m, h.last_truth->y_m, h.last_truth->yaw_rad};
    s.controller = state->controller;
    s.seed = controller::RobotSeed(trial_seed + handover_index + 1, r.robot_id);
    s.next_event_seq = state->next_event_seq;
    s.next_telemetry_seq = state->next_telemetry_seq;
    plan.handover.robots.push_back(s);
    taken.push_back(&r);
    // The robot's clock went on while it was silent (real time, or sim time at `speed`).
    const double factor = speed > 0.0 ? speed : 0.0;
    const double silent_ns = std::max<double>(0.0, static_cast<double>(now_recv_ns - state->recv_ns));
    t_ns.push_back(state->t_ns + static_cast<int64_t>(std::llround(silent_ns * factor)));
  }
  // One clock per process: the latest of its robots'.
  plan.handover.t0_ns = t_ns.empty() ? 0 : *std::max_element(t_ns.begin(), t_ns.end());
  plan.handover.t0_unix_ns = speed > 0.0 ? now_recv_ns : 0;  // the recorder clock is CLOCK_REALTIME
  for (size_t i = 0; i < taken.size(); ++i) {
    plan.details.push_back(Detail(*taken[i], plan.handover.robots[i], plan.handover.t0_ns));
  }
  return plan;
}

}  // namespace swarm::orchestrator
