#include "robot_agent/controller/collision_memory.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/angles.h"

namespace swarm::controller {
namespace {

// Squared-distance pre-checks with a relative margin, so that only points
// near the range pay for std::hypot (slow, but the exact comparison used).
constexpr double kMargin = 1e-9;
bool SurelyFartherThan(double dx, double dy, double r) {
  const double far = r * (1.0 + kMargin);
  return dx * dx + dy * dy > far * far;
}
bool SurelyNearerThan(double dx, double dy, double r) {
  const double near = r * (1.0 - kMargin);
  return dx * dx + dy * dy < near * near;
}

}  // namespace

bool CollisionMemory::Add(double x_m, double y_m, wire::ObstacleKind kind) {
  const double range = RangeOf(kind);
  for (const MemoryPoint& p : points_) {
    if (SurelyFartherThan(p.x_m - x_m, p.y_m - y_m, range)) continue;
    if (std::hypot(p.x_m - x_m, p.y_m - y_m) < range) return false;
  }
  points_.push_back(MemoryPoint{x_m, y_m, kind, false, -1});
  clear_valid_ = false;
  active_.push_back(points_.size() - 1);
  if (kind == wire::ObstacleKind::kRobot) ++robot_count_;
  if (kind == wire::ObstacleKind::kBoundary) ++boundary_count_;
  return true;
}

std::vector<MemoryChange> CollisionMemory::Update(double x_m, double y_m) {
  // Visits only the active points, in index order, so the changes come in the
  // same order as from a scan of all points (the others cannot change).
  std::vector<MemoryChange> changes;
  size_t erased = 0;  // points erased so far this call: later indices shift down
  size_t kept = 0;
  for (size_t k = 0; k < active_.size(); ++k) {
    const size_t i = active_[k] - erased;
    MemoryPoint& p = points_[i];
    if (!p.escaped) {
      const double range = RangeOf(p.kind);
      if (!SurelyNearerThan(p.x_m - x_m, p.y_m - y_m, range) && std::hypot(p.x_m - x_m, p.y_m - y_m) > range) {
        p.escaped = true;
        clear_valid_ = false;  // a new point FindBanned may return
        if (p.kind == wire::ObstacleKind::kRobot) p.countdown_ticks = memory_ticks_;
        changes.push_back({MemoryChange::Kind::kEscaped, p});
      }
    } else if (p.countdown_ticks > 0) {
      if (--p.countdown_ticks == 0) {
        changes.push_back({MemoryChange::Kind::kForgotten, p});
        if (p.kind == wire::ObstacleKind::kRobot) --robot_count_;
        if (p.kind == wire::ObstacleKind::kBoundary) --boundary_count_;
        points_.erase(points_.begin() + static_cast<std::ptrdiff_t>(i));
        ++erased;
        continue;
      }
    }
    if (!p.escaped || p.countdown_ticks > 0) active_[kept++] = i;
  }
  active_.resize(kept);
  return changes;
}

std::optional<BannedHit> CollisionMemory::FindBanned(const wire::Pose2D& pose_odom, bool include_boundary,
                                                     BannedBearing bearing_rule) const {
  if (clear_valid_ && clear_include_boundary_ == include_boundary) {
    const double mx = pose_odom.x_m - clear_x_m_, my = pose_odom.y_m - clear_y_m_;
    if (mx * mx + my * my < clear_slack_m_ * clear_slack_m_) return std::nullopt;
  }
  double nearest_d2 = std::numeric_limits<double>::infinity();  // over the points it may return
  for (size_t i = 0; i < points_.size(); ++i) {
    const MemoryPoint& p = points_[i];
    if (!p.escaped) continue;
    if (p.kind == wire::ObstacleKind::kBoundary && !include_boundary) continue;
    const double dx = p.x_m - pose_odom.x_m, dy = p.y_m - pose_odom.y_m;
    const double d2 = dx * dx + dy * dy;
    if (d2 < nearest_d2 || std::isnan(d2)) nearest_d2 = d2;  // a NaN sticks: no skipping then
    const double range = RangeOf(p.kind);
    if (SurelyFartherThan(dx, dy, range)) continue;
    const double distance = std::hypot(dx, dy);
    if (distance > range) continue;
    double bearing = 0.0;
    if (bearing_rule == BannedBearing::kAppendix) {
      // int AngObWRTRob = atan(dy / dx) * 180 / PI; abs(currentheading - A) < 90 (<= 90 robots)
      const double a_deg = std::trunc(std::atan(dy / dx) * 180.0 / kPi);
      const double off_deg = std::abs(std::trunc(RadToDeg(pose_odom.yaw_rad)) - a_deg);
      if (p.kind == wire::ObstacleKind::kBoundary ? off_deg >= 90.0 : off_deg > 90.0) continue;
      bearing = DegToRad(a_deg);
    } else {
      bearing = WrapToPi(std::atan2(dy, dx) - pose_odom.yaw_rad);
      if (std::abs(bearing) >= kPi / 2.0) continue;
    }
    clear_valid_ = false;
    return BannedHit{i, bearing, distance};
  }
  // Nothing found: the robot can move (nearest - range) before any point can
  // come within range. Margins (relative 1e-6, absolute 1 nm) dwarf the
  // rounding of these sums, so a skipped query is one the scan would also
  // have found empty.
  const double slack_m = (std::sqrt(nearest_d2) - std::max(range_m_, boundary_range_m_)) * (1.0 - 1e-6) - 1e-9;
  clear_valid_ = true;
  clear_include_boundary_ = include_boundary;
  clear_x_m_ = pose_odom.x_m;
  clear_y_m_ = pose_odom.y_m;
  clear_slack_m_ = slack_m > 0.0 ? slack_m : 0.0;
  return std::nullopt;
}

void CollisionMemory::Restore(const std::vector<MemoryPoint>& points) {
  points_ = points;
  active_.clear();
  robot_count_ = 0;
  boundary_count_ = 0;
  for (size_t i = 0; i < points_.size(); ++i) {
    const MemoryPoint& p = points_[i];
    if (!p.escaped || p.countdown_ticks > 0) active_.push_back(i);  // what Update() can still change
    if (p.kind == wire::ObstacleKind::kRobot) ++robot_count_;
    if (p.kind == wire::ObstacleKind::kBoundary) ++boundary_count_;
  }
  clear_valid_ = false;
}

uint16_t CollisionMemory::Count(wire::ObstacleKind kind) const {
  if (kind == wire::ObstacleKind::kRobot) return robot_count_;
  if (kind == wire::ObstacleKind::kBoundary) return boundary_count_;
  uint16_t n = 0;
  for (const MemoryPoint& p : points_) n += p.kind == kind ? 1 : 0;
  return n;
}

}  // namespace swarm::controller
