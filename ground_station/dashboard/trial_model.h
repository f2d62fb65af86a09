// TrialModel: the dashboard's in-memory, DOWNSAMPLED view of one trial log,
// fed row by row as the log grows. trial_json.h renders it as the JSON the
// page reads; this file only ingests and keeps.
//
// What it keeps (and why it stays small for 50 robots at 100 Hz):
//   * truth and odometry paths per robot, decimated by PathDecimator (1 cm /
//     1 s); the raw 100 Hz streams are never stored or sent;
//   * coverage from truth with the analysis library's CoverageGrid (fed every
//     raw truth sample, so C(t) is exact), its C(t) series, and the trial time
//     each grid cell was first covered (so the page redraws the map at any
//     slider time from one compact grid);
//   * FSM state as run-length segments (FsmTimeline), served binned;
//   * events (all; they are sparse), the agents table, per-robot counters;
//   * hand-overs to sim stand-ins (HANDOVER events): from then on the robot's
//     truth is the stand-in's subject's, not the dead body's;
//   * the SE(2)/Sim(2) alignment of each robot's odometry to its truth
//     (analysis::AlignRobot on the decimated paths), refitted at most every
//     `align_period_s` of trial time.
// Times: every sample is mapped to trial time (ns since START) with the
// analysis library's TrialClock, fixed when the model is built. Positions:
// truth in the mocap frame, odometry in each robot's odom frame.
//
// Every stored item carries a stamp from one model-wide counter; endpoints
// take `after=<stamp>` and return only newer items, so the page fetches deltas.
// Not thread-safe: the owner (DashboardServer) serialises access.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analysis/alignment.h"
#include "analysis/clock.h"
#include "analysis/coverage.h"
#include "ground_station/dashboard/fsm_timeline.h"
#include "ground_station/dashboard/path_decimator.h"
#include "ground_station/log/log_reader.h"

namespace swarm::dashboard {

struct ModelOptions {
  DecimationOptions truth_path;  // display decimation of mocap truth
  DecimationOptions odom_path;   // display decimation of telemetry
  analysis::CoverageOptions coverage{.series_period_s = 0.5};
  // The paths fed to the fit are decimated (>= 1 point a second), so the
  // truth interpolation may bridge up to that interval.
  analysis::AlignmentOptions alignment{.max_gap_s = 1.5};
  double align_period_s = 2.0;  // refit cadence, trial time
  size_t max_events = 200000;   // events kept in memory (oldest dropped beyond)
  int max_map_cells = 250000;   // coverage map sent to the page: coarser blocks beyond this

  // Empty when valid, else a message naming the bad field.
  std::string Validate() const;
};

// Last-change stamps, one per resource the page fetches (/api/<name>): the
// model-wide change counter at that resource's newest change, so the page
// fetches only the resources whose stamp moved.
struct ResourceStamps {
  uint64_t coverage = 0, tracks = 0, robots = 0, events = 0, fsm = 0, trial = 0;
  bool operator==(const ResourceStamps&) const = default;
};

class TrialModel {
 public:
  // One robot as the model keeps it.
  struct Robot {
    std::string robot_id;
    log::AgentRow agent;  // empty fields until the agents table names it
    bool in_agents = false;
    PathDecimator truth;
    PathDecimator odom;
    FsmTimeline fsm;
    int64_t telemetry_rows = 0;
    int64_t truth_rows = 0;
    int64_t memory_size = -1;
    std::string fsm_state;
    int64_t last_recv_ns = 0;
    int64_t collisions = 0;
    int64_t collisions_robot = 0;
    int64_t collisions_boundary = 0;
    analysis::RobotAlignment alignment;
    bool aligned_once = false;
    // Hand-overs to sim stand-ins (HANDOVER events): where the track changes.
    struct Handover {
      int64_t t_ns;             // trial time
      std::string from, to;     // kinds, "REAL" / "SIM"
      std::string subject_before;
      double x_m = 0.0, y_m = 0.0;  // where the stand-in started, mocap frame
    };
    std::vector<Handover> handovers;
    Robot(const std::string& id, const ModelOptions& o) : robot_id(id), truth(o.truth_path), odom(o.odom_path) {}
  };
  // One C(t) point (t_s since START), with the stamp it was added under.
  struct CoverageItem {
    double t_s;
    double coverage;
    uint64_t stamp;
  };
  // One event as the model keeps it.
  struct EventItem {
    analysis::EventSample row;
    int64_t id;    // 1-based order of arrival in this model
    int64_t t_ns;  // trial time
  };


  // `arena` from the log (LogReader::Arena()); `clock` estimated from the
  // log's first samples.
  TrialModel(const ModelOptions& options, const analysis::ArenaPolygon& arena, const analysis::TrialClock& clock);

  // Ingestion, in log order (rows as the recorder library's LogReader gives them).
  void SetTrial(const log::TrialRow& trial, int64_t schema_version);
  void SetAgents(const std::vector<log::AgentRow>& agents);
  void AddTelemetry(const analysis::OdomSample& row);
  void AddMocap(const analysis::TruthSample& row);
  void AddEvent(const analysis::EventSample& row);
  // The robot's latest telemetry memory_size (not part of OdomSample).
  void SetMemorySize(const std::string& robot_id, int64_t memory_size);
  // After a batch: records the coverage map times, refits alignment when due.
  // `force_align` refits now (a finished log's final state).
  void EndBatch(bool force_align);

  const ResourceStamps& stamps() const { return stamps_; }
  // Latest trial time seen in any stream, ns since START.
  int64_t t_end_ns() const { return t_end_ns_; }
  bool live() const { return trial_ && !trial_->stop_ns; }
  bool HasRobot(const std::string& robot_id) const { return robots_.count(robot_id) != 0; }
  std::vector<std::string> robot_ids() const;
  size_t coverage_points() const { return coverage_.size(); }
  std::optional<double> t95_s() const { return grid_ ? grid_->t_target_s() : std::nullopt; }
  double coverage_now() const { return grid_ ? grid_->coverage() : 0.0; }
  // Raw rows ingested (all tables), for tests and logs.
  int64_t rows_ingested() const { return rows_ingested_; }
  const std::string& arena_error() const { return arena_error_; }

  // What the views read (trial_json.h).
  const ModelOptions& options() const { return options_; }
  const analysis::TrialClock& clock() const { return clock_; }
  const std::optional<log::TrialRow>& trial() const { return trial_; }
  int64_t schema_version() const { return schema_version_; }
  const analysis::ArenaPolygon& arena() const { return arena_; }
  // Null when the arena is missing or invalid (arena_error() says why).
  const analysis::CoverageGrid* grid() const { return grid_.get(); }
  // Trial time (s) cell (i, j) of grid() was first covered, < 0 while not covered.
  float FirstCoveredS(int i, int j) const {
    return first_covered_s_[static_cast<size_t>(j) * static_cast<size_t>(grid_->cols()) + static_cast<size_t>(i)];
  }
  const std::map<std::string, std::unique_ptr<Robot>>& robots() const { return robots_; }
  // FSM state names in order of first appearance (FsmTimeline values index them).
  const std::vector<std::string>& state_names() const { return state_names_; }
  const std::vector<CoverageItem>& coverage_series() const { return coverage_; }
  // The newest events (at most options().max_events), in arrival order.
  const std::vector<EventItem>& events() const { return events_; }
  int64_t events_total() const { return events_total_; }
  // Recorder clock (ns) of the newest row of any table.
  int64_t max_recv_ns() const { return max_recv_ns_; }

 private:
  Robot& RobotFor(const std::string& robot_id);
  Robot* RobotForSubject(const std::string& subject);
  void AddHandover(Robot& r, const analysis::EventSample& row, int64_t t_ns);
  int StateIndex(const std::string& state);
  void Touch(uint64_t* resource_stamp);
  void Align();
  void UpdateMap();

  ModelOptions options_;
  analysis::TrialClock clock_;
  std::unique_ptr<analysis::CoverageGrid> grid_;
  std::string arena_error_;
  analysis::ArenaPolygon arena_;
  std::optional<log::TrialRow> trial_;
  int64_t schema_version_ = 0;
  std::map<std::string, std::unique_ptr<Robot>> robots_;
  std::map<std::string, std::string> subject_to_robot_;
  std::vector<std::string> state_names_;
  std::vector<CoverageItem> coverage_;
  size_t series_copied_ = 0;
  // Trial time (s) each grid cell was first covered, < 0 while not covered.
  std::vector<float> first_covered_s_;
  // Bounding box (mocap frame) of truth added since the last map update.
  double dirty_x0_ = 0, dirty_y0_ = 0, dirty_x1_ = 0, dirty_y1_ = 0;
  bool dirty_ = false;
  int64_t dirty_t_ns_ = 0;
  int64_t last_map_t_ns_ = 0;
  std::vector<EventItem> events_;
  int64_t events_total_ = 0;
  int64_t t_end_ns_ = 0;
  int64_t last_align_t_ns_ = 0;
  int64_t max_recv_ns_ = 0;
  int64_t rows_ingested_ = 0;
  uint64_t stamp_ = 0;
  ResourceStamps stamps_;
};


}  // namespace swarm::dashboard
