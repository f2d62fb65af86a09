#include "analysis/trial_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>

namespace swarm::analysis {

void AnalysisOptions::Validate() const {
  coverage.Validate();
  alignment.Validate();
  events.Validate();
  if (!(clock.offset_quantile >= 0.0 && clock.offset_quantile <= 1.0)) {
    throw std::invalid_argument("clock.offset_quantile must be in [0, 1]");
  }
}

ArenaBounds BoundsOf(const ArenaPolygon& arena) {
  ArenaBounds b;
  if (arena.vertices.empty()) return b;
  b.x_min_m = b.x_max_m = arena.vertices[0].x_m;
  b.y_min_m = b.y_max_m = arena.vertices[0].y_m;
  for (const Point2& p : arena.vertices) {
    b.x_min_m = std::min(b.x_min_m, p.x_m);
    b.x_max_m = std::max(b.x_max_m, p.x_m);
    b.y_min_m = std::min(b.y_min_m, p.y_m);
    b.y_max_m = std::max(b.y_max_m, p.y_m);
  }
  return b;
}

namespace {

// The part of `track` in [from_ns, to_ns).
PoseTrack Slice(const PoseTrack& track, int64_t from_ns, int64_t to_ns) {
  PoseTrack out;
  for (const TimedPose& p : track.poses()) {
    if (p.t_ns >= from_ns && p.t_ns < to_ns) out.Add(p);
  }
  return out;
}

}  // namespace

std::vector<SegmentResult> AlignSegments(const RobotResult& r, const std::vector<AgentSegment>& segments,
                                         int64_t end_ns, const AlignmentOptions& options) {
  std::vector<SegmentResult> out;
  for (size_t i = 0; i < segments.size(); ++i) {
    const int64_t from = i == 0 ? std::numeric_limits<int64_t>::min() : segments[i].t_ns;
    const int64_t to = i + 1 < segments.size() ? segments[i + 1].t_ns : std::numeric_limits<int64_t>::max();
    SegmentResult s;
    s.segment = segments[i];
    s.t_start_s = i == 0 ? 0.0 : 1e-9 * static_cast<double>(from);
    s.t_end_s = 1e-9 * static_cast<double>(std::min(to, end_ns));
    const PoseTrack truth = Slice(r.truth, from, to);
    if (!truth.empty()) s.start_W = truth.poses().front();
    s.alignment = AlignRobot(r.agent.robot_id, Slice(r.odom, from, to), truth, options);
    out.push_back(std::move(s));
  }
  return out;
}

namespace {

// Who the trial's robots are: index k into TrialAnalysis::robots by robot id
// and by mocap subject, and each robot's segments (who it was over time).
struct Roster {
  std::map<std::string, size_t> robot_index, subject_robot;
  std::vector<std::vector<AgentSegment>> segments;

  // Whether `subject` carries robot k's truth at trial time tau: the subject
  // of the segment in force, or of a later one (a stand-in's subject is only
  // ever its own, even in the moments before its segment's recorded start);
  // an earlier segment's subject from the change on is the body left behind.
  bool SubjectInForce(size_t k, const std::string& subject, int64_t tau) const {
    const std::vector<AgentSegment>& segs = segments[k];
    if (segs.size() < 2) return true;
    size_t now = 0;
    for (size_t i = 0; i < segs.size(); ++i) {
      if (segs[i].t_ns <= tau) now = i;
    }
    for (size_t i = now; i < segs.size(); ++i) {
      if ((segs[i].mocap_subject.empty() ? segs[i].robot_id : segs[i].mocap_subject) == subject) return true;
    }
    return false;
  }
};

// Robots: agents first, then ids only seen in the data; one RobotResult each
// in `out`, in id order.
Roster MakeRoster(const TrialData& data, TrialAnalysis& out) {
  std::map<std::string, AgentInfo> agents;
  for (const AgentInfo& a : data.agents) agents[a.robot_id] = a;
  for (const OdomSample& s : data.odom) {
    if (!agents.count(s.robot_id)) agents[s.robot_id] = AgentInfo{s.robot_id, wire::AgentKind::kReal, "", ""};
  }
  for (const EventSample& e : data.events) {
    if (!agents.count(e.robot_id)) agents[e.robot_id] = AgentInfo{e.robot_id, wire::AgentKind::kReal, "", ""};
  }
  Roster roster;
  for (const auto& [id, agent] : agents) {
    roster.robot_index[id] = out.robots.size();
    roster.subject_robot[agent.Subject()] = out.robots.size();
    RobotResult r;
    r.agent = agent;
    out.robots.push_back(std::move(r));
  }
  // Segments per robot (log order = time order); a robot handed over takes
  // its stand-in's subject too.
  roster.segments.resize(out.robots.size());
  for (const AgentSegment& s : data.segments) {
    const auto it = roster.robot_index.find(s.robot_id);
    if (it == roster.robot_index.end()) continue;
    roster.segments[it->second].push_back(s);
    roster.subject_robot[s.mocap_subject.empty() ? s.robot_id : s.mocap_subject] = it->second;
  }
  return roster;
}

// A truth row's place on the trial axis: its time, its row and its robot.
struct TruthRef {
  int64_t tau_ns;
  uint32_t index;
  int32_t robot;
};

// The truth rows of the trial's robots on the trial axis, sorted by time (then
// row); counts the occluded ones and names the subjects of no robot in `out`.
// Log rows come grouped or interleaved by source; the last lookup is cached.
std::vector<TruthRef> TruthOnTrialAxis(const TrialData& data, const Roster& roster, TrialAnalysis& out) {
  std::vector<TruthRef> order;
  order.reserve(data.truth.size());
  const std::string* cached_subject = nullptr;
  int32_t cached_robot = -1;
  // Every clock maps t_ns -> t_ns + offset (clock.h): one offset per robot.
  std::vector<int64_t> truth_offset_ns;
  for (const RobotResult& r : out.robots) {
    truth_offset_ns.push_back(out.clock.TruthToTrial(r.agent.Subject(), 0));  // per subject below when handed over
  }
  for (size_t i = 0; i < data.truth.size(); ++i) {
    const TruthSample& s = data.truth[i];
    if (!cached_subject || s.subject != *cached_subject) {
      auto it = roster.subject_robot.find(s.subject);
      cached_subject = &s.subject;
      cached_robot = it == roster.subject_robot.end() ? -1 : static_cast<int32_t>(it->second);
    }
    if (cached_robot < 0) {
      // Not a robot of this trial (a calibration object, a robot not taking part).
      if (std::find(out.ignored_subjects.begin(), out.ignored_subjects.end(), s.subject) == out.ignored_subjects.end()) {
        out.ignored_subjects.push_back(s.subject);
      }
      continue;
    }
    const size_t k = static_cast<size_t>(cached_robot);
    // A non-finite pose is as good as an occluded one (the recorder rejects
    // such rows, but a hand-made log may hold them).
    if (s.occluded || !std::isfinite(s.x_m) || !std::isfinite(s.y_m) || !std::isfinite(s.yaw_rad)) {
      ++out.robots[k].truth_occluded;
      continue;
    }
    const int64_t tau =
        roster.segments[k].size() < 2 ? s.t_ns + truth_offset_ns[k] : out.clock.TruthToTrial(s.subject, s.t_ns);
    if (!roster.SubjectInForce(k, s.subject, tau)) continue;  // the body a stand-in replaced
    order.push_back({tau, static_cast<uint32_t>(i), cached_robot});
  }
  std::sort(order.begin(), order.end(), [](const TruthRef& a, const TruthRef& b) {
    return a.tau_ns != b.tau_ns ? a.tau_ns < b.tau_ns : a.index < b.index;
  });
  return order;
}

// Truth into each robot's track and into the coverage grid, in time order.
// Returns the last truth time on the trial axis (0 for none).
int64_t AddTruth(const TrialData& data, const std::vector<TruthRef>& order, TrialAnalysis& out) {
  std::vector<size_t> truth_count(out.robots.size(), 0);
  for (const TruthRef& ref : order) ++truth_count[static_cast<size_t>(ref.robot)];
  for (size_t k = 0; k < out.robots.size(); ++k) out.robots[k].truth.Reserve(truth_count[k]);
  int64_t last_ns = 0;
  for (const TruthRef& ref : order) {
    const TruthSample& s = data.truth[ref.index];
    RobotResult& r = out.robots[static_cast<size_t>(ref.robot)];
    r.truth.Add({ref.tau_ns, s.x_m, s.y_m, s.yaw_rad});
    out.coverage->Add(r.agent.Subject(), ref.tau_ns, s.x_m, s.y_m);
    last_ns = std::max(last_ns, ref.tau_ns);
  }
  return last_ns;
}

// Dead reckoning onto the trial axis into each robot's track (non-finite
// poses counted, not kept). Returns the last odometry time (0 for none).
int64_t AddOdometry(const TrialData& data, Roster& roster, TrialAnalysis& out) {
  std::vector<int64_t> odom_offset_ns;
  for (const RobotResult& r : out.robots) odom_offset_ns.push_back(out.clock.RobotToTrial(r.agent.robot_id, 0));
  std::vector<size_t> odom_count(out.robots.size(), 0);
  for (const OdomSample& s : data.odom) ++odom_count[roster.robot_index[s.robot_id]];
  for (size_t k = 0; k < out.robots.size(); ++k) out.robots[k].odom.Reserve(odom_count[k]);
  int64_t last_ns = 0;
  const std::string* cached_id = nullptr;
  size_t cached_index = 0;
  for (const OdomSample& s : data.odom) {
    if (!cached_id || s.robot_id != *cached_id) {
      cached_id = &s.robot_id;
      cached_index = roster.robot_index[s.robot_id];
    }
    RobotResult& r = out.robots[cached_index];
    if (!std::isfinite(s.x_m) || !std::isfinite(s.y_m) || !std::isfinite(s.yaw_rad)) {
      ++r.odom_invalid;
      continue;
    }
    const int64_t tau = s.t_ns + odom_offset_ns[cached_index];
    last_ns = std::max(last_ns, tau);
    r.odom.Add({tau, s.x_m, s.y_m, s.yaw_rad});
  }
  return last_ns;
}

// Each robot's events on the trial axis, by robot id, in log order.
std::map<std::string, std::vector<EventSample>> EventsOnTrialAxis(const TrialData& data, const TrialClock& clock) {
  std::map<std::string, std::vector<EventSample>> events;
  for (const EventSample& e : data.events) {
    EventSample copy = e;
    // AGENT_LOST rows carry ns since START on the recorder clock already.
    if (!wire::WrittenByGroundStation(e.kind)) copy.t_ns = clock.RobotToTrial(e.robot_id, e.t_ns);
    events[e.robot_id].push_back(std::move(copy));
  }
  return events;
}

// The coverage figures once every pose is in, up to last_ns.
void FinishCoverage(int64_t last_ns, const AnalysisOptions& options, TrialAnalysis& out) {
  out.coverage->Finish(last_ns);
  out.t95_s = out.coverage->t_target_s();
  out.coverage_final = out.coverage->coverage();
  out.coverage_whole_final = out.coverage->coverage_whole();
  out.coverage_levelled_off = CoverageLevelsOffBelow(out.coverage->series(), options.coverage.target);
  out.duration_s = 1e-9 * static_cast<double>(last_ns);
}

// Robot k's alignment (whole trial and per segment), events judged against
// the others' truth, its remembered points and their extent.
void AnalyzeRobot(size_t k, const std::vector<AgentSegment>& segments, std::vector<EventSample>& ev,
                  int64_t last_ns, const AnalysisOptions& options, TrialAnalysis& out) {
  RobotResult& r = out.robots[k];
  r.alignment = AlignRobot(r.agent.robot_id, r.odom, r.truth, options.alignment);
  if (segments.size() > 1) r.segments = AlignSegments(r, segments, last_ns, options.alignment);
  std::vector<const PoseTrack*> others;
  for (size_t m = 0; m < out.robots.size(); ++m) {
    if (m != k && !out.robots[m].truth.empty()) others.push_back(&out.robots[m].truth);
  }
  std::stable_sort(ev.begin(), ev.end(), [](const EventSample& a, const EventSample& b) { return a.t_ns < b.t_ns; });
  r.events = AnalyzeRobotEvents(r.agent.robot_id, ev, r.truth, others, options.events);
  for (const EventSample& e : ev) {
    if (e.kind != wire::EventKind::kPointStored) continue;
    if (e.obstacle_kind == wire::ObstacleKind::kBoundary) r.boundary_points_odom.push_back({e.point_x_m, e.point_y_m});
    if (e.obstacle_kind == wire::ObstacleKind::kRobot) r.robot_points_odom.push_back({e.point_x_m, e.point_y_m});
  }
  AddHeadExtent(r.boundary_points_odom, out.bounds.x_max_m - out.bounds.x_min_m,
                out.bounds.y_max_m - out.bounds.y_min_m, &r.alignment);
}

}  // namespace

TrialAnalysis AnalyzeTrial(const TrialData& data, const AnalysisOptions& options) {
  options.Validate();
  TrialAnalysis out;
  out.arena = data.arena;
  out.bounds = BoundsOf(data.arena);
  out.coverage = std::make_unique<CoverageGrid>(data.arena, options.coverage);
  out.clock = TrialClock::Estimate(data, options.clock);
  Roster roster = MakeRoster(data, out);
  const int64_t truth_last_ns = AddTruth(data, TruthOnTrialAxis(data, roster, out), out);
  const int64_t last_ns = std::max(truth_last_ns, AddOdometry(data, roster, out));
  std::map<std::string, std::vector<EventSample>> events = EventsOnTrialAxis(data, out.clock);
  for (RobotResult& r : out.robots) {
    r.truth.Sort();
    r.odom.Sort();
  }
  FinishCoverage(last_ns, options, out);
  for (size_t k = 0; k < out.robots.size(); ++k) {
    AnalyzeRobot(k, roster.segments[k], events[out.robots[k].agent.robot_id], last_ns, options, out);
  }
  return out;
}

}  // namespace swarm::analysis
