// Uniform-grid broad phase over the arena's bounding box, so sensing and
// contacts look only at nearby walls and robots and the cost per robot does
// not grow with the number of robots.
//
// Cells are square, `cell_m` wide, in the world frame. Walls are binned once
// (each cell lists the walls within `wall_reach_m` of any point of the cell);
// robots are re-binned every tick into per-cell linked lists (cost linear in
// the number of robots, not in the number of cells).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "sim_agents/geometry.h"

namespace swarm::sim {

class UniformGrid {
 public:
  UniformGrid() = default;
  UniformGrid(Vec2 min, Vec2 max, double cell_m, const std::vector<Segment>& walls, double wall_reach_m);

  int CellX(double x) const { return Clamp(static_cast<int>((x - min_.x) * inv_cell_), nx_); }
  int CellY(double y) const { return Clamp(static_cast<int>((y - min_.y) * inv_cell_), ny_); }
  int Cell(Vec2 p) const { return CellY(p.y) * nx_ + CellX(p.x); }
  int nx() const { return nx_; }
  int ny() const { return ny_; }

  // Walls near cell c: indices into the wall list, [begin, end).
  const uint32_t* WallsBegin(int c) const { return wall_index_.data() + wall_start_[c]; }
  const uint32_t* WallsEnd(int c) const { return wall_index_.data() + wall_start_[c + 1]; }

  // Re-bins the robots at `positions` (only those with active[i] != 0).
  void BinRobots(const std::vector<Vec2>& positions, const std::vector<uint8_t>& active);
  // Calls f(j) for every robot binned in the 3 x 3 cells around p's cell
  // (cells in row order, robots in index order) until f returns false.
  // Returns false if f stopped it.
  template <typename F>
  bool ForEachRobotNear(Vec2 p, F&& f) const {
    const int cx = CellX(p.x);
    const int cy = CellY(p.y);
    for (int y = std::max(0, cy - 1); y <= std::min(ny_ - 1, cy + 1); ++y) {
      for (int x = std::max(0, cx - 1); x <= std::min(nx_ - 1, cx + 1); ++x) {
        for (int32_t j = head_[y * nx_ + x]; j >= 0; j = next_[j]) {
          if (!f(static_cast<size_t>(j))) return false;
        }
      }
    }
    return true;
  }
  // The cell robot j was binned in (-1 if it was not active).
  int32_t BinnedCell(size_t j) const { return cell_of_[j]; }

  size_t bytes() const;

 private:
  static int Clamp(int v, int n) { return v < 0 ? 0 : (v >= n ? n - 1 : v); }
  Vec2 min_;
  double inv_cell_ = 1.0;
  int nx_ = 1;
  int ny_ = 1;
  std::vector<uint32_t> wall_start_;
  std::vector<uint32_t> wall_index_;
  std::vector<int32_t> head_;      // per cell: first robot, -1 = none
  std::vector<int32_t> next_;      // per robot: next robot in its cell
  std::vector<int32_t> cell_of_;   // per robot: its cell, -1 = not binned
  std::vector<uint32_t> occupied_; // cells with robots (to clear them)
};

}  // namespace swarm::sim
