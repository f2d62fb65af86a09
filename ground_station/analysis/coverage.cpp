#include "ground_station/analysis/coverage.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarm::analysis {

void CoverageOptions::Validate() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) throw std::invalid_argument(std::string("coverage.") + name + " must be > 0");
  };
  positive(cell_m, "cell_m");
  positive(robot_radius_m, "robot_radius_m");
  positive(max_gap_s, "max_gap_s");
  positive(series_period_s, "series_period_s");
  if (!(target > 0.0 && target <= 1.0)) throw std::invalid_argument("coverage.target must be in (0, 1]");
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

bool InsideArena(const ArenaPolygon& arena, double x_m, double y_m) {
  if (!InsidePolygon(arena.vertices, x_m, y_m)) return false;
  for (const auto& hole : arena.holes) {
    if (hole.size() >= 3 && InsidePolygon(hole, x_m, y_m)) return false;
  }
  return true;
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
      if (InsideArena(arena, x0_m_ + (i + 0.5) * c, y)) {
        mask_[Index(i, j)] = 1;
        ++arena_cells_;
      }
    }
  }
  if (arena_cells_ == 0) throw std::invalid_argument("arena polygon contains no grid cell centre");
}

double CoverageGrid::coverage() const {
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
        if (mask[i]) ++covered_cells_;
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
