#include "analysis/coverage.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "analysis/option_checks.h"

namespace swarm::analysis {

void CoverageOptions::Validate() const {
  RequirePositive(cell_m, "coverage.cell_m");
  RequirePositive(robot_radius_m, "coverage.robot_radius_m");
  RequirePositive(max_gap_s, "coverage.max_gap_s");
  RequirePositive(series_period_s, "coverage.series_period_s");
  if (!(target > 0.0 && target <= 1.0)) throw std::invalid_argument("coverage.target must be in (0, 1]");
  RequireNonNegative(wall_clearance_m, "coverage.wall_clearance_m");
}

bool InsidePolygon(const std::vector<Point2>& polygon, double x, double y) {
  bool inside = false;
  const size_t n = polygon.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[j];
    if ((a.y_m > y) != (b.y_m > y)) {
      const double x_cross = a.x_m + (y - a.y_m) * (b.x_m - a.x_m) / (b.y_m - a.y_m);
      if (x < x_cross) inside = !inside;
    }
  }
  return inside;
}

bool CoverageLevelsOffBelow(const std::vector<CoveragePoint>& series, double target) {
  if (series.size() < 2 || series.back().coverage >= target) return false;
  const double t_end = series.back().t_s;
  const double span_s = std::max(60.0, 0.25 * t_end);
  if (t_end < span_s) return false;  // too short to tell
  const double t_from = t_end - span_s;
  // Coverage at t_from: the last point at or before it (the series is monotone).
  double c_from = series.front().coverage;
  for (const CoveragePoint& p : series) {
    if (p.t_s > t_from) break;
    c_from = p.coverage;
  }
  return series.back().coverage - c_from < 0.005;
}

bool InsideArena(const ArenaPolygon& arena, double x_m, double y_m) {
  if (!InsidePolygon(arena.vertices, x_m, y_m)) return false;
  for (const auto& hole : arena.holes) {
    if (hole.size() >= 3 && InsidePolygon(hole, x_m, y_m)) return false;
  }
  return true;
}

namespace {

double DistanceToSegment(const Point2& a, const Point2& b, double x, double y) {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  const double len2 = dx * dx + dy * dy;
  double u = len2 > 0.0 ? ((x - a.x_m) * dx + (y - a.y_m) * dy) / len2 : 0.0;
  u = std::clamp(u, 0.0, 1.0);
  return std::hypot(x - (a.x_m + u * dx), y - (a.y_m + u * dy));
}

double DistanceToRing(const std::vector<Point2>& ring, double x, double y) {
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) d = std::min(d, DistanceToSegment(ring[j], ring[i], x, y));
  return d;
}

}  // namespace

double DistanceToWalls(const ArenaPolygon& arena, double x_m, double y_m) {
  double d = arena.vertices.empty() ? std::numeric_limits<double>::infinity() : DistanceToRing(arena.vertices, x_m, y_m);
  for (const auto& hole : arena.holes) {
    if (hole.size() >= 2) d = std::min(d, DistanceToRing(hole, x_m, y_m));
  }
  return d;
}

CoverageGrid::CoverageGrid(const ArenaPolygon& arena, const CoverageOptions& options) : options_(options) {
  options_.Validate();
  if (arena.vertices.size() < 3) throw std::invalid_argument("arena polygon needs at least 3 vertices");
  double x_min = arena.vertices[0].x_m, x_max = x_min, y_min = arena.vertices[0].y_m, y_max = y_min;
  for (const Point2& p : arena.vertices) {
    if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m)) throw std::invalid_argument("arena polygon vertex is not finite");
    x_min = std::min(x_min, p.x_m);
    x_max = std::max(x_max, p.x_m);
    y_min = std::min(y_min, p.y_m);
    y_max = std::max(y_max, p.y_m);
  }
  const double c = options_.cell_m;
  if (x_max - x_min < c || y_max - y_min < c) throw std::invalid_argument("arena polygon is smaller than one cell");
  const double max_cells = 1e8;
  if ((x_max - x_min) / c * (y_max - y_min) / c > max_cells) {
    throw std::invalid_argument("coverage.cell_m too small for this arena (more than 1e8 cells)");
  }
  x0_m_ = x_min;
  y0_m_ = y_min;
  cols_ = static_cast<int>(std::ceil((x_max - x_min) / c - 1e-9));
  rows_ = static_cast<int>(std::ceil((y_max - y_min) / c - 1e-9));
  mask_.assign(static_cast<size_t>(cols_) * static_cast<size_t>(rows_), 0);
  covered_.assign(mask_.size(), 0);
  for (int j = 0; j < rows_; ++j) {
    const double y = y0_m_ + (j + 0.5) * c;
    for (int i = 0; i < cols_; ++i) {
      const double x = x0_m_ + (i + 0.5) * c;
      if (!InsideArena(arena, x, y)) continue;
      ++arena_cells_;
      const bool coverable = options_.wall_clearance_m <= 0.0 || DistanceToWalls(arena, x, y) >= options_.wall_clearance_m;
      mask_[Index(i, j)] = coverable ? kCoverable : kBand;
      if (coverable) ++coverable_cells_;
    }
  }
  if (arena_cells_ == 0) throw std::invalid_argument("arena polygon contains no grid cell centre");
  if (coverable_cells_ == 0) {
    throw std::invalid_argument("coverage.wall_clearance_m = " + std::to_string(options_.wall_clearance_m) +
                                " m leaves no coverable cell in this arena");
  }
}

double CoverageGrid::coverage() const {
  return static_cast<double>(covered_coverable_cells_) / static_cast<double>(coverable_cells_);
}

double CoverageGrid::coverage_whole() const {
  return static_cast<double>(covered_cells_) / static_cast<double>(arena_cells_);
}

// Marks every cell whose centre is within r of segment AB (a capsule).
void CoverageGrid::Sweep(double ax, double ay, double bx, double by) {
  const double c = options_.cell_m;
  const double r = options_.robot_radius_m;
  const double r2 = r * r;
  const int i_lo = std::max(0, static_cast<int>(std::floor((std::min(ax, bx) - r - x0_m_) / c)));
  const int i_hi = std::min(cols_ - 1, static_cast<int>(std::floor((std::max(ax, bx) + r - x0_m_) / c)));
  const int j_lo = std::max(0, static_cast<int>(std::floor((std::min(ay, by) - r - y0_m_) / c)));
  const int j_hi = std::min(rows_ - 1, static_cast<int>(std::floor((std::max(ay, by) + r - y0_m_) / c)));
  if (i_lo > i_hi || j_lo > j_hi) return;
  const double dx = bx - ax, dy = by - ay;
  const double len2 = dx * dx + dy * dy;
  const double inv_len2 = len2 > 0.0 ? 1.0 / len2 : 0.0;
  for (int j = j_lo; j <= j_hi; ++j) {
    const double py = y0_m_ + (j + 0.5) * c;
    uint8_t* cov = &covered_[Index(0, j)];
    const uint8_t* mask = &mask_[Index(0, j)];
    for (int i = i_lo; i <= i_hi; ++i) {
      if (cov[i]) continue;
      const double px = x0_m_ + (i + 0.5) * c;
      // Distance from the cell centre to the segment: project, clamp, measure.
      double u = ((px - ax) * dx + (py - ay) * dy) * inv_len2;
      u = std::clamp(u, 0.0, 1.0);
      const double ex = px - (ax + u * dx), ey = py - (ay + u * dy);
      if (ex * ex + ey * ey <= r2) {
        cov[i] = 1;
        if (mask[i] != kOutside) ++covered_cells_;
        if (mask[i] == kCoverable) ++covered_coverable_cells_;
      }
    }
  }
}

void CoverageGrid::Record(int64_t t_ns) {
  const double t_s = 1e-9 * static_cast<double>(t_ns);
  if (!t_target_s_ && coverage() >= options_.target) {
    t_target_s_ = t_s;
    series_.push_back({t_s, coverage()});
    last_series_t_ns_ = t_ns;
    have_series_ = true;
    return;
  }
  const auto period_ns = static_cast<int64_t>(options_.series_period_s * 1e9);
  if (!have_series_ || t_ns - last_series_t_ns_ >= period_ns) {
    series_.push_back({t_s, coverage()});
    last_series_t_ns_ = t_ns;
    have_series_ = true;
  }
}

void CoverageGrid::Add(const std::string& subject, int64_t t_ns, double x_m, double y_m) {
  if (!std::isfinite(x_m) || !std::isfinite(y_m)) return;
  Last& last = last_[subject];
  if (last.valid && t_ns < last.t_ns) return;  // out of order for this subject
  if (t_ns >= 0) {
    const auto max_gap_ns = static_cast<int64_t>(options_.max_gap_s * 1e9);
    if (last.valid && t_ns - last.t_ns <= max_gap_ns) {
      Sweep(last.x_m, last.y_m, x_m, y_m);
    } else {
      Sweep(x_m, y_m, x_m, y_m);
    }
    Record(t_ns);
  }
  last = Last{t_ns, x_m, y_m, true};
}

void CoverageGrid::Finish(int64_t t_ns) {
  const double t_s = 1e-9 * static_cast<double>(t_ns);
  if (series_.empty() || series_.back().t_s < t_s) series_.push_back({t_s, coverage()});
}

}  // namespace swarm::analysis
