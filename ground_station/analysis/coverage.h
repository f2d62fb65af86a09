// CoverageGrid: the fraction of the arena swept by the robots' bodies, from
// truth, incrementally (thesis Table 4-1, DESIGN.md "Analysis definitions").
//
// The arena's bounding box (mocap frame) is cut into square cells of
// `cell_m`; a cell counts when its centre lies inside the arena polygon (and
// outside its holes). A cell is covered once its centre has been within
// `robot_radius_m` of a robot's centre at some instant: between two
// successive valid truth poses of one subject the body is swept along the
// straight segment (a capsule), unless the two poses are more than
// `max_gap_s` apart (occlusion or dropout), in which case only the new pose's
// disc is stamped. C(t) = covered cells / arena cells.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "ground_station/analysis/samples.h"

namespace swarm::analysis {

struct CoverageOptions {
  double cell_m = 0.01;            // grid cell side
  double robot_radius_m = 0.035;   // e-puck body radius
  double max_gap_s = 0.5;          // longest truth gap swept across
  double series_period_s = 1.0;    // spacing of the C(t) series points
  double target = 0.95;            // C at which T_target (T95) is taken
  // Throws std::invalid_argument naming the field.
  void Validate() const;
};

struct CoveragePoint {
  double t_s = 0.0;       // trial time, s since START
  double coverage = 0.0;  // [0, 1]
};

class CoverageGrid {
 public:
  // Throws std::invalid_argument for bad options or an arena polygon with
  // fewer than 3 vertices or zero area.
  CoverageGrid(const ArenaPolygon& arena, const CoverageOptions& options);

  // A valid truth pose of `subject` at trial time `t_ns` (mocap frame).
  // Samples of one subject must come in time order; samples at t < 0 (before
  // START) only set the subject's last pose. Out-of-order samples of one
  // subject are ignored.
  void Add(const std::string& subject, int64_t t_ns, double x_m, double y_m);
  // Appends the series' final point at `t_ns` (call at the end of the trial).
  void Finish(int64_t t_ns);

  double coverage() const;
  // First trial time (s) at which C >= target, nullopt if never.
  std::optional<double> t_target_s() const { return t_target_s_; }
  const std::vector<CoveragePoint>& series() const { return series_; }

  // Grid geometry and state (for maps): cell (i, j) has centre
  // (x0_m + (i + 0.5) cell_m, y0_m + (j + 0.5) cell_m); row-major, j * cols + i.
  int cols() const { return cols_; }
  int rows() const { return rows_; }
  double x0_m() const { return x0_m_; }
  double y0_m() const { return y0_m_; }
  double cell_m() const { return options_.cell_m; }
  bool InArena(int i, int j) const { return mask_[Index(i, j)] != 0; }
  bool Covered(int i, int j) const { return covered_[Index(i, j)] != 0; }
  size_t arena_cells() const { return arena_cells_; }
  size_t covered_cells() const { return covered_cells_; }

 private:
  struct Last {
    int64_t t_ns = 0;
    double x_m = 0.0, y_m = 0.0;
    bool valid = false;
  };
  size_t Index(int i, int j) const { return static_cast<size_t>(j) * static_cast<size_t>(cols_) + static_cast<size_t>(i); }
  void Sweep(double ax, double ay, double bx, double by);
  void Record(int64_t t_ns);

  CoverageOptions options_;
  int cols_ = 0, rows_ = 0;
  double x0_m_ = 0.0, y0_m_ = 0.0;
  std::vector<uint8_t> mask_;
  std::vector<uint8_t> covered_;
  size_t arena_cells_ = 0;
  size_t covered_cells_ = 0;
  std::unordered_map<std::string, Last> last_;
  std::vector<CoveragePoint> series_;
  int64_t last_series_t_ns_ = 0;
  bool have_series_ = false;
  std::optional<double> t_target_s_;
};

// True when p lies inside the polygon (even-odd rule; boundary cases either way).
bool InsidePolygon(const std::vector<Point2>& polygon, double x_m, double y_m);
bool InsideArena(const ArenaPolygon& arena, double x_m, double y_m);

}  // namespace swarm::analysis
