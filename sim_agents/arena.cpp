#include "sim_agents/arena.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/angles.h"

namespace swarm::sim {

Polygon ToPolygon(const std::vector<Point2>& points) {
  Polygon out;
  for (const Point2& p : points) out.push_back({p.x_m, p.y_m});
  return out;
}

double SignedArea(const Polygon& polygon) {
  double a = 0.0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    a += Cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  }
  return 0.5 * a;
}

bool PointInPolygon(const Polygon& polygon, Vec2 p) {
  bool inside = false;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec2 a = polygon[i];
    const Vec2 b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) {
      inside = !inside;
    }
  }
  return inside;
}

namespace {

void CheckPolygon(const Polygon& polygon, const std::string& field) {
  if (polygon.size() < 3) {
    throw std::invalid_argument(field + ": a polygon needs at least 3 vertices, got " +
                                std::to_string(polygon.size()));
  }
  for (const Vec2& v : polygon) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) {
      throw std::invalid_argument(field + ": vertex coordinates must be finite");
    }
  }
  if (std::fabs(SignedArea(polygon)) < 1e-9) {
    throw std::invalid_argument(field + ": polygon has zero area");
  }
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (adjacent) continue;
      if (SegmentsIntersect(polygon[i], polygon[(i + 1) % n], polygon[j], polygon[(j + 1) % n])) {
        throw std::invalid_argument(field + ": polygon crosses itself (edges " + std::to_string(i) +
                                    " and " + std::to_string(j) + ")");
      }
    }
  }
}

bool PolygonsCross(const Polygon& p, const Polygon& q) {
  for (size_t i = 0; i < p.size(); ++i) {
    for (size_t j = 0; j < q.size(); ++j) {
      if (SegmentsIntersect(p[i], p[(i + 1) % p.size()], q[j], q[(j + 1) % q.size()])) return true;
    }
  }
  return false;
}

void AddWalls(const Polygon& polygon, std::vector<Segment>& walls) {
  for (size_t i = 0; i < polygon.size(); ++i) {
    walls.push_back({polygon[i], polygon[(i + 1) % polygon.size()]});
  }
}

}  // namespace

Arena::Arena(Polygon outer, std::vector<Polygon> obstacles, const std::string& field)
    : outer_(std::move(outer)), obstacles_(std::move(obstacles)) {
  CheckPolygon(outer_, field + ".outer");
  free_area_m2_ = std::fabs(SignedArea(outer_));
  for (size_t k = 0; k < obstacles_.size(); ++k) {
    const std::string name = field + ".obstacles[" + std::to_string(k) + "]";
    CheckPolygon(obstacles_[k], name);
    if (PolygonsCross(outer_, obstacles_[k]) || !PointInPolygon(outer_, obstacles_[k][0])) {
      throw std::invalid_argument(name + ": obstacle must lie strictly inside the outer polygon");
    }
    for (size_t m = 0; m < k; ++m) {
      if (PolygonsCross(obstacles_[m], obstacles_[k]) || PointInPolygon(obstacles_[m], obstacles_[k][0]) ||
          PointInPolygon(obstacles_[k], obstacles_[m][0])) {
        throw std::invalid_argument(name + ": obstacle overlaps obstacles[" + std::to_string(m) + "]");
      }
    }
    free_area_m2_ -= std::fabs(SignedArea(obstacles_[k]));
  }
  AddWalls(outer_, walls_);
  for (const Polygon& o : obstacles_) AddWalls(o, walls_);
  min_ = max_ = outer_[0];
  for (const Vec2& v : outer_) {
    min_ = {std::min(min_.x, v.x), std::min(min_.y, v.y)};
    max_ = {std::max(max_.x, v.x), std::max(max_.y, v.y)};
  }
}

Arena Arena::Rectangle(double width_m, double height_m) {
  if (!(width_m > 0.0) || !(height_m > 0.0)) {
    throw std::invalid_argument("arena.width_m/height_m: must be > 0");
  }
  return Arena({{0, 0}, {width_m, 0}, {width_m, height_m}, {0, height_m}}, {});
}

Arena Arena::DeadEnd(double theta_rad, double mouth_width_m, double depth_m, double entry_length_m) {
  if (!(theta_rad >= 0.0) || !(theta_rad < kPi)) {
    throw std::invalid_argument("arena.theta_deg: must be in [0, 180)");
  }
  if (!(mouth_width_m > 0.0)) throw std::invalid_argument("arena.mouth_width_m: must be > 0");
  if (!(depth_m > 0.0)) throw std::invalid_argument("arena.depth_m: must be > 0");
  if (!(entry_length_m > 0.0)) throw std::invalid_argument("arena.entry_length_m: must be > 0");
  const double h = 0.5 * mouth_width_m;
  const double t = std::tan(0.5 * theta_rad);
  Polygon p = {{-entry_length_m, -h}, {0.0, -h}};
  const double vertex_x = t > 0.0 ? h / t : kPi * 1e9;
  if (vertex_x <= depth_m) {
    p.push_back({vertex_x, 0.0});
  } else {
    const double end_h = h - depth_m * t;
    p.push_back({depth_m, -end_h});
    p.push_back({depth_m, end_h});
  }
  p.push_back({0.0, h});
  p.push_back({-entry_length_m, h});
  return Arena(std::move(p), {});
}

Arena Arena::DeadEndCorner(double theta_rad, double wall_length_m, double back_m) {
  constexpr double kPi = 3.14159265358979323846;
  if (!(theta_rad >= 0.0) || !(theta_rad < kPi / 2.0)) throw std::invalid_argument("arena.theta_deg: must be in [0, 90)");
  if (!(wall_length_m > 0.0)) throw std::invalid_argument("arena.wall_length_m: must be > 0");
  if (!(back_m > 0.0)) throw std::invalid_argument("arena.back_m: must be > 0");
  const double ex = -wall_length_m * std::sin(theta_rad);  // the walls' far ends
  const double ey = wall_length_m * std::cos(theta_rad);
  const double bx = ex - back_m;
  Polygon p = {{ex, -ey}};
  if (theta_rad > 0.0) p.push_back({0.0, 0.0});  // at 0 the corner is a point of a straight wall
  p.push_back({ex, ey});
  p.push_back({bx, ey});
  p.push_back({bx, -ey});
  return Arena(std::move(p), {});
}

bool Arena::Contains(Vec2 p) const {
  if (!PointInPolygon(outer_, p)) return false;
  for (const Polygon& o : obstacles_) {
    if (PointInPolygon(o, p)) return false;
  }
  return true;
}

double Arena::WallDistance(Vec2 p) const {
  double best = kNoHit;
  for (const Segment& s : walls_) best = std::min(best, DistanceToSegment2(s, p));
  return std::sqrt(best);
}

}  // namespace swarm::sim
