#include "sim_agents/broad_phase.h"

#include <algorithm>
#include <cmath>

namespace swarm::sim {

namespace {
// Distance between a segment and an axis-aligned box (0 if they touch).
double SegmentBoxDistance(const Segment& s, Vec2 lo, Vec2 hi) {
  auto inside = [&](Vec2 p) { return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y; };
  if (inside(s.a) || inside(s.b)) return 0.0;
  const Vec2 c[4] = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
  double best = kNoHit;
  for (int i = 0; i < 4; ++i) {
    const Vec2 p = c[i];
    const Vec2 q = c[(i + 1) % 4];
    if (SegmentsIntersect(s.a, s.b, p, q)) return 0.0;
    best = std::min(best, DistanceToSegment2(s, p));
    best = std::min(best, DistanceToSegment2({p, q}, s.a));
    best = std::min(best, DistanceToSegment2({p, q}, s.b));
  }
  return std::sqrt(best);
}
}  // namespace

UniformGrid::UniformGrid(Vec2 min, Vec2 max, double cell_m, const std::vector<Segment>& walls,
                         double wall_reach_m)
    : min_(min), inv_cell_(1.0 / cell_m) {
  nx_ = std::max(1, static_cast<int>(std::ceil((max.x - min.x) * inv_cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((max.y - min.y) * inv_cell_)));
  const int cells = nx_ * ny_;
  wall_start_.assign(cells + 1, 0);
  std::vector<std::vector<uint32_t>> lists(cells);
  for (uint32_t w = 0; w < walls.size(); ++w) {
    const Segment& s = walls[w];
    // Only the cells of the segment's reach-expanded bounding box can qualify.
    const int x0 = CellX(std::min(s.a.x, s.b.x) - wall_reach_m);
    const int x1 = CellX(std::max(s.a.x, s.b.x) + wall_reach_m);
    const int y0 = CellY(std::min(s.a.y, s.b.y) - wall_reach_m);
    const int y1 = CellY(std::max(s.a.y, s.b.y) + wall_reach_m);
    for (int cy = y0; cy <= y1; ++cy) {
      for (int cx = x0; cx <= x1; ++cx) {
        // Edge cells are open-ended (Cell() clamps), so extend them outward.
        Vec2 lo{min_.x + cx * cell_m, min_.y + cy * cell_m};
        Vec2 hi{lo.x + cell_m, lo.y + cell_m};
        if (cx == 0) lo.x = -1e9;
        if (cy == 0) lo.y = -1e9;
        if (cx == nx_ - 1) hi.x = 1e9;
        if (cy == ny_ - 1) hi.y = 1e9;
        if (SegmentBoxDistance(s, lo, hi) <= wall_reach_m) lists[cy * nx_ + cx].push_back(w);
      }
    }
  }
  for (int c = 0; c < cells; ++c) {
    wall_start_[c + 1] = wall_start_[c] + static_cast<uint32_t>(lists[c].size());
    wall_index_.insert(wall_index_.end(), lists[c].begin(), lists[c].end());
  }
  head_.assign(cells, -1);
}

void UniformGrid::BinRobots(const std::vector<Vec2>& positions, const std::vector<uint8_t>& active) {
  for (uint32_t c : occupied_) head_[c] = -1;
  occupied_.clear();
  const size_t n = positions.size();
  next_.assign(n, -1);
  cell_of_.assign(n, -1);
  // Insert from the last robot to the first so each list runs in index order.
  for (size_t k = n; k-- > 0;) {
    if (!active[k]) continue;
    const uint32_t c = static_cast<uint32_t>(Cell(positions[k]));
    cell_of_[k] = static_cast<int32_t>(c);
    if (head_[c] < 0) occupied_.push_back(c);
    next_[k] = head_[c];
    head_[c] = static_cast<int32_t>(k);
  }
}

size_t UniformGrid::bytes() const {
  return (wall_start_.capacity() + wall_index_.capacity() + occupied_.capacity()) * sizeof(uint32_t) +
         (head_.capacity() + next_.capacity() + cell_of_.capacity()) * sizeof(int32_t);
}

}  // namespace swarm::sim
