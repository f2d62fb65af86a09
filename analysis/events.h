// Event statistics of one robot, judged against truth (thesis Tables 4-2, 4-4).
//
// Collisions: EV_CAMERA_RESULT events, one per confirmed obstacle the robot
// faced and classified; counted by the decided obstacle kind.
// Misrecognition: at a collision's trial time the robot's own truth position
// is looked up; the obstacle is truly a robot when another subject's truth
// centre is within `near_robot_m` of it, else truly boundary. A collision
// classified ROBOT with no robot near, or BOUNDARY with a robot near, is a
// misrecognition. Rate = misrecognitions / judged collisions. Collisions
// without the robot's own truth at that time are counted as unjudged; other
// robots without truth at that time are taken as not near.
// Escape (Table 4-4): an episode starts at an EV_OBSTACLE_CONFIRMED while the
// robot is not already escaping; its escape time is the trial time until the
// robot's truth centre is first at least `escape_distance_m` from where it was
// at the episode's start. Confirmations during an episode are its `contacts`.
// An episode that never escapes before the truth ends has no escape time (NA).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis/pose_track.h"
#include "analysis/samples.h"

namespace swarm::analysis {

struct EventOptions {
  double near_robot_m = 0.15;       // centre distance at which another robot counts as the obstacle
  double escape_distance_m = 0.15;  // distance from the first contact that ends an escape episode
  double max_gap_s = 0.25;          // longest truth gap interpolated across
  // Throws std::invalid_argument naming the field.
  void Validate() const;
};

// One classified collision, judged against truth.
struct JudgedCollision {
  double t_s = 0.0;  // trial time
  wire::ObstacleKind classified = wire::ObstacleKind::kUnknown;
  wire::CameraClass camera_class = wire::CameraClass::kNone;
  bool judged = false;
  wire::ObstacleKind truth = wire::ObstacleKind::kUnknown;  // valid when judged
  double x_m = 0.0, y_m = 0.0;  // robot's truth position (mocap frame), valid when judged
  std::optional<double> nearest_robot_m;  // centre distance to the nearest other robot with truth
  bool misrecognised() const { return judged && classified != wire::ObstacleKind::kUnknown && classified != truth; }
};

struct EscapeEpisode {
  double start_s = 0.0;              // trial time of the first contact
  std::optional<double> escape_s;    // seconds until escaped, nullopt = never (NA)
  int contacts = 1;                  // obstacle confirmations during the episode
  double x_m = 0.0, y_m = 0.0;       // truth position at the start
};

struct RobotEventStats {
  std::string robot_id;
  std::map<std::string, size_t> counts;  // events by kind name ("OBSTACLE_CONFIRMED", ...)
  size_t collisions_robot = 0;     // CAMERA_RESULT classified ROBOT
  size_t collisions_boundary = 0;  // CAMERA_RESULT classified BOUNDARY
  size_t collisions_unknown = 0;
  size_t judged = 0;
  size_t unjudged = 0;
  size_t boundary_as_robot = 0;  // truly boundary, classified robot
  size_t robot_as_boundary = 0;  // truly robot, classified boundary
  size_t truth_boundary = 0;     // judged collisions that were truly boundary
  size_t truth_robot = 0;
  std::optional<double> misrecognition_rate;  // (boundary_as_robot + robot_as_boundary) / judged
  std::vector<JudgedCollision> collisions;
  std::vector<EscapeEpisode> escapes;
  std::optional<double> escape_mean_s;  // over the escaped episodes
  std::optional<double> escape_max_s;
  size_t escapes_never = 0;
};

// What the collision memory did over a trial, from the robots' own events (no
// truth needed): how many points were stored, refused as duplicates and
// forgotten, and how many repels came from a sensed obstacle against how many
// from a remembered point (the banned area). Impact range and memory time act
// on coverage only through the banned repels and the repel step; this says
// how often the first happens (experiments/table4_1_memory).
struct MemoryActivity {
  size_t points_robot = 0;            // POINT_STORED, kind robot
  size_t points_boundary = 0;         // POINT_STORED, kind boundary
  size_t points_duplicate = 0;        // POINT_DUPLICATE
  size_t points_forgotten = 0;        // POINT_FORGOTTEN
  size_t repels_obstacle = 0;         // REPEL_OBSTACLE
  size_t repels_banned = 0;           // REPEL_BANNED, any kind of point
  size_t repels_banned_boundary = 0;  // of those, from a boundary point (banned_repel_boundary)
  bool operator==(const MemoryActivity&) const = default;
};

// Counts `events` (any robots, any order).
MemoryActivity CountMemoryActivity(const std::vector<EventSample>& events);

// `events`: this robot's events with `t_ns` already on the trial time axis,
// time-sorted. `own_truth`: this robot's truth track; `others`: every other
// robot's truth track.
RobotEventStats AnalyzeRobotEvents(const std::string& robot_id, const std::vector<EventSample>& events,
                                   const PoseTrack& own_truth, const std::vector<const PoseTrack*>& others,
                                   const EventOptions& options);

}  // namespace swarm::analysis
