#include "robot_agent/controller/collision_memory.h"

#include <cmath>

#include "robot_agent/controller/angles.h"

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
  for (const MemoryPoint& p : points_) {
    if (p.kind != kind || SurelyFartherThan(p.x_m - x_m, p.y_m - y_m, range_m_)) continue;
    if (std::hypot(p.x_m - x_m, p.y_m - y_m) < range_m_) return false;
  }
  points_.push_back(MemoryPoint{x_m, y_m, kind, false, -1});
  return true;
}

std::vector<MemoryChange> CollisionMemory::Update(double x_m, double y_m) {
  std::vector<MemoryChange> changes;
  for (size_t i = 0; i < points_.size();) {
    MemoryPoint& p = points_[i];
    if (!p.escaped) {
      if (!SurelyNearerThan(p.x_m - x_m, p.y_m - y_m, range_m_) && std::hypot(p.x_m - x_m, p.y_m - y_m) > range_m_) {
        p.escaped = true;
        if (p.kind == wire::ObstacleKind::kRobot) p.countdown_ticks = memory_ticks_;
        changes.push_back({MemoryChange::Kind::kEscaped, p});
      }
    } else if (p.countdown_ticks > 0) {
      if (--p.countdown_ticks == 0) {
        changes.push_back({MemoryChange::Kind::kForgotten, p});
        points_.erase(points_.begin() + static_cast<std::ptrdiff_t>(i));
        continue;
      }
    }
    ++i;
  }
  return changes;
}

std::optional<BannedHit> CollisionMemory::FindBanned(const wire::Pose2D& pose_odom,
                                                     bool include_boundary) const {
  for (size_t i = 0; i < points_.size(); ++i) {
    const MemoryPoint& p = points_[i];
    if (!p.escaped) continue;
    if (p.kind == wire::ObstacleKind::kBoundary && !include_boundary) continue;
    const double dx = p.x_m - pose_odom.x_m, dy = p.y_m - pose_odom.y_m;
    if (SurelyFartherThan(dx, dy, range_m_)) continue;
    const double distance = std::hypot(dx, dy);
    if (distance > range_m_) continue;
    const double bearing = WrapToPi(std::atan2(dy, dx) - pose_odom.yaw_rad);
    if (std::abs(bearing) >= kPi / 2.0) continue;
    return BannedHit{i, bearing, distance};
  }
  return std::nullopt;
}

uint16_t CollisionMemory::Count(wire::ObstacleKind kind) const {
  uint16_t n = 0;
  for (const MemoryPoint& p : points_) n += p.kind == kind ? 1 : 0;
  return n;
}

}  // namespace swarm::controller
