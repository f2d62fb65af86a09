#include "ground_station/dashboard/trial_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/clock.h"
#include "idl/wire_names.h"
#include "sim_agents/handover.h"
#include "spec/controller_params_io.h"

namespace swarm::dashboard {
std::string ModelOptions::Validate() const {
  if (std::string e = truth_path.Validate(); !e.empty()) return "truth_path." + e;
  if (std::string e = odom_path.Validate(); !e.empty()) return "odom_path." + e;
  try {
    coverage.Validate();
    alignment.Validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  if (!(align_period_s > 0.0)) return "align_period_s must be > 0";
  if (max_events < 1) return "max_events must be >= 1";
  if (max_map_cells < 100) return "max_map_cells must be >= 100";
  return "";
}

TrialModel::TrialModel(const ModelOptions& options, const analysis::ArenaPolygon& arena,
                       const analysis::TrialClock& clock)
    : options_(options), clock_(clock), arena_(arena) {
  if (arena.vertices.size() >= 3) {
    try {
      grid_ = std::make_unique<analysis::CoverageGrid>(arena, options_.coverage);
      first_covered_s_.assign(static_cast<size_t>(grid_->cols()) * static_cast<size_t>(grid_->rows()), -1.0f);
    } catch (const std::invalid_argument& e) {
      arena_error_ = std::string("arena: ") + e.what();
    }
  }
}

void TrialModel::Touch(uint64_t* resource_stamp) { *resource_stamp = ++stamp_; }

int TrialModel::StateIndex(const std::string& state) {
  const auto it = std::find(state_names_.begin(), state_names_.end(), state);
  if (it != state_names_.end()) return static_cast<int>(it - state_names_.begin());
  state_names_.push_back(state);
  Touch(&stamps_.trial);
  return static_cast<int>(state_names_.size() - 1);
}

std::vector<std::string> TrialModel::robot_ids() const {
  std::vector<std::string> ids;
  for (const auto& [id, r] : robots_) ids.push_back(id);
  return ids;
}

TrialModel::Robot& TrialModel::RobotFor(const std::string& robot_id) {
  auto& slot = robots_[robot_id];
  if (!slot) {
    slot = std::make_unique<Robot>(robot_id, options_);
    slot->agent.info.robot_id = robot_id;
    Touch(&stamps_.trial);
  }
  return *slot;
}

namespace {

// The value of "key" in a flat JSON object (a HANDOVER detail): a string's
// text or a number's / array's text; empty if missing.
std::string JsonValue(const std::string& json, const std::string& key) {
  const std::string k = "\"" + key + "\":";
  const size_t at = json.find(k);
  if (at == std::string::npos) return "";
  size_t b = at + k.size();
  if (b < json.size() && json[b] == '"') {
    const size_t e = json.find('"', b + 1);
    return e == std::string::npos ? "" : json.substr(b + 1, e - b - 1);
  }
  const size_t e = json.find_first_of(json[b] == '[' ? "]" : ",}", b);
  return e == std::string::npos ? "" : json.substr(b, e - b + (json[b] == '[' ? 1 : 0));
}

}  // namespace

void TrialModel::AddHandover(Robot& r, const analysis::EventSample& row, int64_t t_ns) {
  Robot::Handover h;
  h.t_ns = t_ns;
  h.from = JsonValue(row.detail, "from");
  h.to = JsonValue(row.detail, "to");
  h.subject_before = JsonValue(row.detail, "subject_before");
  const std::string pose = JsonValue(row.detail, "pose_W");  // [x,y,yaw]
  if (std::sscanf(pose.c_str(), "[%lf,%lf", &h.x_m, &h.y_m) != 2) h.x_m = h.y_m = std::nan("");
  const std::string after = JsonValue(row.detail, "subject_after");
  if (!after.empty()) subject_to_robot_[after] = r.robot_id;
  // A robot whose process died keeps its subject: nothing of it is left to hide.
  if (h.subject_before == after) h.subject_before.clear();
  r.handovers.push_back(h);
  Touch(&stamps_.robots);
  Touch(&stamps_.tracks);
}

TrialModel::Robot* TrialModel::RobotForSubject(const std::string& subject) {
  auto it = subject_to_robot_.find(subject);
  // A stand-in's subject seen before its HANDOVER row: the robot it stands in for.
  const std::string suffix = sim::StandInSubject("");
  if (it == subject_to_robot_.end() && subject.size() > suffix.size() &&
      subject.compare(subject.size() - suffix.size(), suffix.size(), suffix) == 0) {
    it = subject_to_robot_.find(subject.substr(0, subject.size() - suffix.size()));
  }
  // A subject no agent claims is named like its robot (analysis::AgentInfo::Subject()).
  return &RobotFor(it == subject_to_robot_.end() ? subject : it->second);
}

void TrialModel::SetTrial(const log::TrialRow& trial, int64_t schema_version) {
  const bool changed = !trial_ || trial_->stop_ns != trial.stop_ns || trial_->start_ns != trial.start_ns ||
                       trial_->trial_id != trial.trial_id;
  trial_ = trial;
  schema_version_ = schema_version;
  if (changed) Touch(&stamps_.trial);
}

void TrialModel::SetAgents(const std::vector<log::AgentRow>& agents) {
  bool changed = false;
  for (const log::AgentRow& a : agents) {
    Robot& r = RobotFor(a.info.robot_id);
    const log::AgentRow& old = r.agent;
    if (!r.in_agents || old.info.kind != a.info.kind || old.info.dds_vendor != a.info.dds_vendor ||
        old.state != a.state || old.last_seen_ns != a.last_seen_ns || old.info.mocap_subject != a.info.mocap_subject ||
        old.slot != a.slot) {
      r.agent = a;
      r.in_agents = true;
      changed = true;
    }
    subject_to_robot_[a.info.Subject()] = a.info.robot_id;
    max_recv_ns_ = std::max(max_recv_ns_, a.last_seen_ns);
  }
  if (changed) Touch(&stamps_.robots);
}

void TrialModel::SetMemorySize(const std::string& robot_id, int64_t memory_size) {
  Robot& r = RobotFor(robot_id);
  if (r.memory_size != memory_size) {
    r.memory_size = memory_size;
    Touch(&stamps_.robots);
  }
}

void TrialModel::AddTelemetry(const analysis::OdomSample& row) {
  ++rows_ingested_;
  Robot& r = RobotFor(row.robot_id);
  const int64_t t_ns = clock_.RobotToTrial(row.robot_id, row.t_ns);
  ++r.telemetry_rows;
  r.last_recv_ns = std::max(r.last_recv_ns, row.recv_ns);
  max_recv_ns_ = std::max(max_recv_ns_, row.recv_ns);
  const std::string state = wire::EnumName(row.fsm_state);
  if (r.fsm_state != state) Touch(&stamps_.robots);
  r.fsm_state = state;
  const size_t segments = r.fsm.segments().size();
  r.fsm.Add(t_ns, StateIndex(state));
  if (r.fsm.segments().size() != segments) Touch(&stamps_.fsm);
  if (std::isfinite(row.x_m) && std::isfinite(row.y_m) &&
      r.odom.Offer({{t_ns, row.x_m, row.y_m, row.yaw_rad}, stamp_ + 1})) {
    Touch(&stamps_.tracks);
  }
  t_end_ns_ = std::max(t_end_ns_, t_ns);
}

void TrialModel::AddMocap(const analysis::TruthSample& row) {
  ++rows_ingested_;
  max_recv_ns_ = std::max(max_recv_ns_, row.recv_ns);
  if (row.occluded || !std::isfinite(row.x_m) || !std::isfinite(row.y_m)) return;
  Robot& r = *RobotForSubject(row.subject);
  const int64_t t_ns = clock_.TruthToTrial(row.subject, row.t_ns);
  // After a hand-over the robot is its stand-in: the dead body it left is not its track.
  for (const Robot::Handover& h : r.handovers) {
    if (row.subject == h.subject_before && t_ns >= h.t_ns) return;
  }
  ++r.truth_rows;
  if (grid_) {
    grid_->Add(row.subject, t_ns, row.x_m, row.y_m);
    if (!dirty_) {
      dirty_x0_ = dirty_x1_ = row.x_m;
      dirty_y0_ = dirty_y1_ = row.y_m;
      dirty_ = true;
    }
    dirty_x0_ = std::min(dirty_x0_, row.x_m);
    dirty_x1_ = std::max(dirty_x1_, row.x_m);
    dirty_y0_ = std::min(dirty_y0_, row.y_m);
    dirty_y1_ = std::max(dirty_y1_, row.y_m);
    dirty_t_ns_ = std::max(dirty_t_ns_, t_ns);
    // Map times are recorded at the series period so a finished log read in
    // large batches still gets first-covered times at that resolution.
    if (t_ns - last_map_t_ns_ >= static_cast<int64_t>(options_.coverage.series_period_s * 1e9)) UpdateMap();
  }
  if (r.truth.Offer({{t_ns, row.x_m, row.y_m, row.yaw_rad}, stamp_ + 1})) Touch(&stamps_.tracks);
  if (t_ns >= 0) t_end_ns_ = std::max(t_end_ns_, t_ns);
}

void TrialModel::UpdateMap() {
  last_map_t_ns_ = dirty_t_ns_;
  if (!grid_ || !dirty_) return;
  dirty_ = false;
  // Only cells near the truth added since the last update can have changed.
  const double margin_m = options_.coverage.robot_radius_m + 2.0 * grid_->cell_m();
  const int i0 = std::max(0, static_cast<int>(std::floor((dirty_x0_ - margin_m - grid_->x0_m()) / grid_->cell_m())));
  const int i1 = std::min(grid_->cols() - 1,
                          static_cast<int>(std::floor((dirty_x1_ + margin_m - grid_->x0_m()) / grid_->cell_m())));
  const int j0 = std::max(0, static_cast<int>(std::floor((dirty_y0_ - margin_m - grid_->y0_m()) / grid_->cell_m())));
  const int j1 = std::min(grid_->rows() - 1,
                          static_cast<int>(std::floor((dirty_y1_ + margin_m - grid_->y0_m()) / grid_->cell_m())));
  const auto t_s = static_cast<float>(std::max(0.0, common::NsToS(dirty_t_ns_)));
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      float& first = first_covered_s_[static_cast<size_t>(j) * static_cast<size_t>(grid_->cols()) +
                                      static_cast<size_t>(i)];
      if (first < 0.0f && grid_->Covered(i, j)) first = t_s;
    }
  }
}

void TrialModel::AddEvent(const analysis::EventSample& row) {
  ++rows_ingested_;
  max_recv_ns_ = std::max(max_recv_ns_, row.recv_ns);
  Robot& r = RobotFor(row.robot_id);
  // AGENT_LOST rows are the ground station's: t_ns is already ns since START.
  const int64_t t_ns =
      wire::WrittenByGroundStation(row.kind) ? row.t_ns : clock_.RobotToTrial(row.robot_id, row.t_ns);
  if (row.kind == wire::EventKind::kObstacleConfirmed) {
    ++r.collisions;
    Touch(&stamps_.robots);
  } else if (row.kind == wire::EventKind::kHandover) {
    AddHandover(r, row, t_ns);
  } else if (row.kind == wire::EventKind::kCameraResult) {
    if (row.obstacle_kind == wire::ObstacleKind::kRobot) ++r.collisions_robot;
    if (row.obstacle_kind == wire::ObstacleKind::kBoundary) ++r.collisions_boundary;
    Touch(&stamps_.robots);
  }
  ++events_total_;
  events_.push_back({row, events_total_, t_ns});
  t_end_ns_ = std::max(t_end_ns_, t_ns);
  if (events_.size() > options_.max_events) events_.erase(events_.begin(), events_.begin() + events_.size() / 10);
  Touch(&stamps_.events);
}

void TrialModel::EndBatch(bool force_align) {
  UpdateMap();
  if (grid_) {
    const auto& series = grid_->series();
    if (series_copied_ < series.size()) {
      Touch(&stamps_.coverage);
      for (; series_copied_ < series.size(); ++series_copied_) {
        coverage_.push_back({series[series_copied_].t_s, series[series_copied_].coverage, stamp_});
      }
    }
  }
  const auto period_ns = static_cast<int64_t>(options_.align_period_s * 1e9);
  if (force_align || t_end_ns_ - last_align_t_ns_ >= period_ns) {
    last_align_t_ns_ = t_end_ns_;
    Align();
  }
}

void TrialModel::Align() {
  for (auto& [id, robot] : robots_) {
    analysis::PoseTrack odom, truth;
    for (const PathPoint& p : robot->odom.points()) odom.Add(p);
    for (const PathPoint& p : robot->truth.points()) truth.Add(p);
    // The newest raw sample too, so a short trial aligns up to its end.
    if (robot->odom.head()) odom.Add(*robot->odom.head());
    if (robot->truth.head()) truth.Add(*robot->truth.head());
    odom.Sort();
    truth.Sort();
    robot->alignment = analysis::AlignRobot(id, odom, truth, options_.alignment);
    robot->alignment.aligned.clear();  // the page maps the odometry itself with the transforms
    robot->aligned_once = true;
  }
  Touch(&stamps_.robots);
}

}  // namespace swarm::dashboard
