#include "ground_station/sweep/sweep_trial.h"

#include <cmath>

#include "analysis/events.h"
#include "analysis/wire_samples.h"
#include "spec/analysis_options.h"
#include "spec/sim_spec_builder.h"
#include "sim_agents/batch.h"

namespace swarm::sweep {

std::vector<std::string> MetricColumns(MetricKind kind) {
  std::vector<std::string> c = {"t95_s", "coverage_final", "coverage_whole_final", "sim_time_s"};
  switch (kind) {
    case MetricKind::kCoverage: break;
    case MetricKind::kMisrecognition:
      c.insert(c.end(), {"boundary_collisions", "boundary_misrecognised", "misrecognition_rate", "robot_collisions",
                         "robot_as_boundary"});
      break;
    case MetricKind::kSelfScale:
      c.insert(c.end(), {"robots", "aligned_robots", "scale", "extent_ratio_x", "extent_ratio_y", "extent_product",
                         "ate_rmse_m", "head_extent_ratio_x", "head_extent_ratio_y", "head_extent_product"});
      break;
    case MetricKind::kEscape: c.insert(c.end(), {"entered", "escaped", "escape_s", "contacts"}); break;
    case MetricKind::kMemory:
      c.insert(c.end(), {"points_robot", "points_boundary", "points_duplicate", "points_forgotten", "repels_obstacle",
                         "repels_banned", "repels_banned_boundary", "banned_share", "banned_per_robot_min"});
      break;
  }
  return c;
}

namespace {

sim::SimSpec SimSpecOf(const spec::TrialSpec& spec) {
  std::vector<std::string> ids;
  for (const spec::RobotSlot& s : spec.robots) ids.push_back(s.id);
  sim::SimSpec s = spec::BuildSimSpec(spec, ids, spec.name);
  sim::Validate(s);
  return s;
}

// What a batch trial keeps besides the live coverage grid: nothing (coverage
// sweeps: the cheap path), the robots' events only (memory: counted, no
// truth needed), or truth, telemetry and events for the full analysis.
enum class Keep { kGridOnly, kEvents, kAll };

// Runs the batch trial. Stops at spec.stop.coverage when > 0.
struct Collected {
  analysis::TrialData data;
  std::unique_ptr<analysis::CoverageGrid> grid;  // coverable area (analysis.wall_clearance_mm)
  double sim_time_s = 0.0;
};

Collected Run(const spec::TrialSpec& spec, Keep keep) {
  const bool collect_all = keep == Keep::kAll;
  const sim::SimSpec sim_spec = SimSpecOf(spec);
  Collected c;
  c.data.arena = spec.arena.Floor();
  for (const sim::RobotSpec& r : sim_spec.robots) {
    analysis::AgentInfo a;
    a.robot_id = r.id;
    a.kind = wire::AgentKind::kSim;
    a.dds_vendor = "batch";
    a.mocap_subject = r.mocap_subject;
    c.data.agents.push_back(a);
  }
  c.grid = std::make_unique<analysis::CoverageGrid>(c.data.arena, spec::AnalysisOptionsFor(spec).coverage);
  const double stop_coverage = spec.stop.coverage;

  sim::BatchCallbacks cb;
  cb.on_truth = [&](const wire::MocapPose& m) {
    if (m.occluded) return;
    c.grid->Add(m.subject, m.t_ns, m.x_m, m.y_m);
    if (collect_all) c.data.truth.push_back(analysis::ToTruthSample(m, m.t_ns));
  };
  if (collect_all) {
    cb.on_telemetry = [&](const wire::Telemetry& t) { c.data.odom.push_back(analysis::ToOdomSample(t, t.t_ns)); };
  }
  if (keep != Keep::kGridOnly) {
    cb.on_event = [&](const wire::RobotEvent& e) { c.data.events.push_back(analysis::ToEventSample(e, e.t_ns)); };
  }
  if (stop_coverage > 0.0) {
    cb.should_stop = [&](uint64_t) { return c.grid->coverage() >= stop_coverage; };
  }
  const sim::BatchResult r = sim::RunBatch(sim_spec, cb);
  c.sim_time_s = r.sim_time_s;
  c.grid->Finish(static_cast<int64_t>(std::llround(r.sim_time_s * 1e9)));
  return c;
}

analysis::AnalysisOptions OptionsOf(const spec::TrialSpec& spec, const TrialSettings& settings) {
  analysis::AnalysisOptions o = spec::AnalysisOptionsFor(spec);
  o.clock.mode = analysis::ClockMode::kSharedSourceClock;  // the sim clock is the trial clock
  o.events.escape_distance_m = settings.escape_distance_m;
  return o;
}

std::optional<double> Ratio(size_t num, size_t den) {
  if (den == 0) return std::nullopt;
  return static_cast<double>(num) / static_cast<double>(den);
}

// The memory metric's columns after the common ones (MetricColumns).
void AppendMemoryActivity(const analysis::MemoryActivity& a, size_t robots, double sim_time_s, TrialMetrics* m) {
  auto count = [](size_t n) { return static_cast<double>(n); };
  m->emplace_back("points_robot", count(a.points_robot));
  m->emplace_back("points_boundary", count(a.points_boundary));
  m->emplace_back("points_duplicate", count(a.points_duplicate));
  m->emplace_back("points_forgotten", count(a.points_forgotten));
  m->emplace_back("repels_obstacle", count(a.repels_obstacle));
  m->emplace_back("repels_banned", count(a.repels_banned));
  m->emplace_back("repels_banned_boundary", count(a.repels_banned_boundary));
  m->emplace_back("banned_share", Ratio(a.repels_banned, a.repels_banned + a.repels_obstacle));
  const double robot_min = count(robots) * sim_time_s / 60.0;
  m->emplace_back("banned_per_robot_min",
                  robot_min > 0 ? std::optional<double>(count(a.repels_banned) / robot_min) : std::nullopt);
}

}  // namespace

analysis::TrialAnalysis AnalyzeSweepTrial(const spec::TrialSpec& spec, const TrialSettings& settings) {
  Collected c = Run(spec, Keep::kAll);
  return analysis::AnalyzeTrial(c.data, OptionsOf(spec, settings));
}

namespace {

// Collisions judged against truth, summed over the robots (Table 4-2).
void AppendMisrecognition(const analysis::TrialAnalysis& a, TrialMetrics& m) {
  size_t truth_boundary = 0, boundary_as_robot = 0, truth_robot = 0, robot_as_boundary = 0;
  for (const analysis::RobotResult& r : a.robots) {
    truth_boundary += r.events.truth_boundary;
    boundary_as_robot += r.events.boundary_as_robot;
    truth_robot += r.events.truth_robot;
    robot_as_boundary += r.events.robot_as_boundary;
  }
  m.emplace_back("boundary_collisions", static_cast<double>(truth_boundary));
  m.emplace_back("boundary_misrecognised", static_cast<double>(boundary_as_robot));
  m.emplace_back("misrecognition_rate", Ratio(boundary_as_robot, truth_boundary));
  m.emplace_back("robot_collisions", static_cast<double>(truth_robot));
  m.emplace_back("robot_as_boundary", static_cast<double>(robot_as_boundary));
}

// The robots' mean scale and extent ratios, and the thesis's head extent
// over the robots that have one (Table 4-3).
void AppendSelfScale(const analysis::TrialAnalysis& a, TrialMetrics& m) {
  double scale = 0, ex = 0, ey = 0, prod = 0, ate = 0;
  size_t n = 0;
  for (const analysis::RobotResult& r : a.robots) {
    const analysis::RobotAlignment& al = r.alignment;
    if (!al.scale || !al.extent_ratio_x || !al.extent_ratio_y || !al.ate_rmse_m) continue;
    scale += *al.scale;
    ex += *al.extent_ratio_x;
    ey += *al.extent_ratio_y;
    prod += *al.extent_ratio_x * *al.extent_ratio_y;
    ate += *al.ate_rmse_m;
    ++n;
  }
  auto mean = [&](double sum) -> std::optional<double> {
    if (n == 0) return std::nullopt;
    return sum / static_cast<double>(n);
  };
  m.emplace_back("robots", static_cast<double>(a.robots.size()));
  m.emplace_back("aligned_robots", static_cast<double>(n));
  m.emplace_back("scale", mean(scale));
  m.emplace_back("extent_ratio_x", mean(ex));
  m.emplace_back("extent_ratio_y", mean(ey));
  m.emplace_back("extent_product", mean(prod));
  m.emplace_back("ate_rmse_m", mean(ate));
  // The thesis's own measure, over the robots that have one.
  double hx = 0, hy = 0, hp = 0;
  size_t nh = 0;
  for (const analysis::RobotResult& r : a.robots) {
    const analysis::RobotAlignment& al = r.alignment;
    if (!al.head_extent_ratio_x || !al.head_extent_ratio_y) continue;
    hx += *al.head_extent_ratio_x;
    hy += *al.head_extent_ratio_y;
    hp += *al.head_extent_ratio_x * *al.head_extent_ratio_y;
    ++nh;
  }
  auto head_mean = [&](double sum) -> std::optional<double> {
    if (nh == 0) return std::nullopt;
    return sum / static_cast<double>(nh);
  };
  m.emplace_back("head_extent_ratio_x", head_mean(hx));
  m.emplace_back("head_extent_ratio_y", head_mean(hy));
  m.emplace_back("head_extent_product", head_mean(hp));
}

// The first escape from the dead end (Table 4-4).
void AppendEscape(const spec::TrialSpec& spec, const analysis::TrialAnalysis& a, TrialMetrics& m) {
  // The first escape episode that starts inside the dead end: for the
  // wedge x >= -r (the body touches the wedge, not the entry corridor's
  // far end); for the corner within kCornerReach_m of its vertex (not at
  // the room's back wall or the walls' far ends).
  constexpr double kCornerReach_m = 0.35;
  const double r = spec.controller.robot_radius_m;
  const bool wedge = spec.arena.dead_end_wedge;
  auto inside = [&](const analysis::EscapeEpisode& e) {
    return wedge ? e.x_m >= -r : std::hypot(e.x_m, e.y_m) <= kCornerReach_m;
  };
  std::optional<analysis::EscapeEpisode> first;
  for (const analysis::RobotResult& rr : a.robots) {
    for (const analysis::EscapeEpisode& e : rr.events.escapes) {
      if (inside(e) && (!first || e.start_s < first->start_s)) first = e;
    }
  }
  m.emplace_back("entered", first ? 1.0 : 0.0);
  m.emplace_back("escaped", first && first->escape_s ? 1.0 : 0.0);
  m.emplace_back("escape_s", first ? first->escape_s : std::nullopt);
  m.emplace_back("contacts", first ? std::optional<double>(first->contacts) : std::nullopt);
}

}  // namespace

TrialMetrics RunSweepTrial(const spec::TrialSpec& spec, const TrialSettings& settings) {
  const Keep keep = settings.metric == MetricKind::kCoverage ? Keep::kGridOnly
                    : settings.metric == MetricKind::kMemory ? Keep::kEvents
                                                             : Keep::kAll;
  Collected c = Run(spec, keep);
  TrialMetrics m;
  m.emplace_back("t95_s", c.grid->t_target_s());
  m.emplace_back("coverage_final", c.grid->coverage());
  m.emplace_back("coverage_whole_final", c.grid->coverage_whole());
  m.emplace_back("sim_time_s", c.sim_time_s);
  if (keep == Keep::kGridOnly) return m;
  if (keep == Keep::kEvents) {
    AppendMemoryActivity(analysis::CountMemoryActivity(c.data.events), spec.robots.size(), c.sim_time_s, &m);
    return m;
  }

  const analysis::TrialAnalysis a = analysis::AnalyzeTrial(c.data, OptionsOf(spec, settings));
  switch (settings.metric) {
    case MetricKind::kCoverage:
    case MetricKind::kMemory: break;
    case MetricKind::kMisrecognition:
      AppendMisrecognition(a, m);
      break;
    case MetricKind::kSelfScale:
      AppendSelfScale(a, m);
      break;
    case MetricKind::kEscape:
      AppendEscape(spec, a, m);
      break;
  }
  return m;
}

}  // namespace swarm::sweep
