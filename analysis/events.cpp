#include "analysis/events.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/option_checks.h"
#include "idl/wire_names.h"

namespace swarm::analysis {

void EventOptions::Validate() const {
  RequirePositive(near_robot_m, "events.near_robot_m");
  RequirePositive(escape_distance_m, "events.escape_distance_m");
  RequirePositive(max_gap_s, "events.max_gap_s");
}

MemoryActivity CountMemoryActivity(const std::vector<EventSample>& events) {
  using K = wire::EventKind;
  MemoryActivity m;
  for (const EventSample& e : events) {
    const bool boundary = e.obstacle_kind == wire::ObstacleKind::kBoundary;
    switch (e.kind) {
      case K::kPointStored:
        if (boundary) ++m.points_boundary;
        else if (e.obstacle_kind == wire::ObstacleKind::kRobot) ++m.points_robot;
        break;
      case K::kPointDuplicate: ++m.points_duplicate; break;
      case K::kPointForgotten: ++m.points_forgotten; break;
      case K::kRepelObstacle: ++m.repels_obstacle; break;
      case K::kRepelBanned:
        ++m.repels_banned;
        if (boundary) ++m.repels_banned_boundary;
        break;
      default: break;
    }
  }
  return m;
}

namespace {

// A camera result (a classified collision) judged against truth: the robot
// was at a robot when another robot's truth is within near_robot_m of its
// own, else at the boundary; unjudged without truth or with no class.
void JudgeCollision(const EventSample& e, const PoseTrack& own_truth, const std::vector<const PoseTrack*>& others,
                    const EventOptions& options, int64_t max_gap_ns, RobotEventStats& out) {
  JudgedCollision c;
  c.t_s = 1e-9 * static_cast<double>(e.t_ns);
  c.classified = e.obstacle_kind;
  c.camera_class = e.camera_class;
  switch (e.obstacle_kind) {
    case wire::ObstacleKind::kRobot: ++out.collisions_robot; break;
    case wire::ObstacleKind::kBoundary: ++out.collisions_boundary; break;
    case wire::ObstacleKind::kUnknown: ++out.collisions_unknown; break;
  }
  if (auto self = own_truth.At(e.t_ns, max_gap_ns); self && e.obstacle_kind != wire::ObstacleKind::kUnknown) {
    c.judged = true;
    c.x_m = self->x_m;
    c.y_m = self->y_m;
    for (const PoseTrack* other : others) {
      if (auto p = other->At(e.t_ns, max_gap_ns)) {
        const double d = std::hypot(p->x_m - self->x_m, p->y_m - self->y_m);
        if (!c.nearest_robot_m || d < *c.nearest_robot_m) c.nearest_robot_m = d;
      }
    }
    const bool near = c.nearest_robot_m && *c.nearest_robot_m <= options.near_robot_m;
    c.truth = near ? wire::ObstacleKind::kRobot : wire::ObstacleKind::kBoundary;
    ++out.judged;
    if (near) {
      ++out.truth_robot;
      if (c.classified == wire::ObstacleKind::kBoundary) ++out.robot_as_boundary;
    } else {
      ++out.truth_boundary;
      if (c.classified == wire::ObstacleKind::kRobot) ++out.boundary_as_robot;
    }
  } else {
    ++out.unjudged;
  }
  out.collisions.push_back(c);
}

// The escape episode a confirmed obstacle at e.t_ns opens: from the robot's
// truth there, until it is escape_distance_m away (escape_s unset: never).
// Sets *escaping_until_ns to when it got away (INT64_MAX: never).
EscapeEpisode OpenEscape(const EventSample& e, const TimedPose& start, const std::vector<TimedPose>& truth,
                         const EventOptions& options, int64_t* escaping_until_ns) {
  EscapeEpisode ep;
  ep.start_s = 1e-9 * static_cast<double>(e.t_ns);
  ep.x_m = start.x_m;
  ep.y_m = start.y_m;
  *escaping_until_ns = INT64_MAX;
  // From the first truth sample at or after the event.
  auto it = std::lower_bound(truth.begin(), truth.end(), e.t_ns,
                             [](const TimedPose& p, int64_t t) { return p.t_ns < t; });
  for (; it != truth.end(); ++it) {
    if (std::hypot(it->x_m - start.x_m, it->y_m - start.y_m) >= options.escape_distance_m) {
      *escaping_until_ns = it->t_ns;
      ep.escape_s = 1e-9 * static_cast<double>(it->t_ns - e.t_ns);
      break;
    }
  }
  return ep;
}

// The misrecognition rate and the escape times' summary, from the lists.
void Summarize(RobotEventStats& out) {
  if (out.judged > 0) {
    out.misrecognition_rate =
        static_cast<double>(out.boundary_as_robot + out.robot_as_boundary) / static_cast<double>(out.judged);
  }
  double sum = 0.0;
  size_t escaped = 0;
  for (const EscapeEpisode& ep : out.escapes) {
    if (!ep.escape_s) {
      ++out.escapes_never;
      continue;
    }
    sum += *ep.escape_s;
    ++escaped;
    out.escape_max_s = std::max(out.escape_max_s.value_or(0.0), *ep.escape_s);
  }
  if (escaped > 0) out.escape_mean_s = sum / static_cast<double>(escaped);
}

}  // namespace

RobotEventStats AnalyzeRobotEvents(const std::string& robot_id, const std::vector<EventSample>& events,
                                   const PoseTrack& own_truth, const std::vector<const PoseTrack*>& others,
                                   const EventOptions& options) {
  options.Validate();
  const auto max_gap_ns = static_cast<int64_t>(options.max_gap_s * 1e9);
  RobotEventStats out;
  out.robot_id = robot_id;
  int64_t escaping_until_ns = INT64_MIN;  // end of the current episode (INT64_MAX: never escaped)
  EscapeEpisode* current = nullptr;
  for (const EventSample& e : events) {
    ++out.counts[wire::EnumName(e.kind)];
    if (e.kind == wire::EventKind::kCameraResult) {
      JudgeCollision(e, own_truth, others, options, max_gap_ns, out);
    } else if (e.kind == wire::EventKind::kObstacleConfirmed) {
      // A contact before the robot got away belongs to the episode open.
      if (current && e.t_ns <= escaping_until_ns) {
        ++current->contacts;
        continue;
      }
      current = nullptr;
      auto start = own_truth.At(e.t_ns, max_gap_ns);
      if (!start) continue;  // no truth: cannot judge an escape
      out.escapes.push_back(OpenEscape(e, *start, own_truth.poses(), options, &escaping_until_ns));
      current = &out.escapes.back();
    }
  }
  Summarize(out);
  return out;
}

}  // namespace swarm::analysis
