// CoverageGrid: the fraction of the arena swept by the robots' bodies, from
// truth, incrementally (thesis Table 4-1, docs/design.md section 9, "Analysis definitions").
//
// The arena's bounding box (mocap frame) is cut into square cells of
// `cell_m`; a cell counts when its centre lies inside the arena polygon (and
// outside its holes). A cell is covered once its centre has been within
// `robot_radius_m` of a robot's centre at some instant: between two
// successive valid truth poses of one subject the body is swept along the
// straight segment (a capsule), unless the two poses are more than
// `max_gap_s` apart (occlusion or dropout), in which case only the new pose's
// disc is stamped.
//
// Coverable area: the arena cells whose centre is at least
// `wall_clearance_m` from every wall (the outer boundary and each hole's
// edges). The band along the walls is where a body never reaches because the
// IR stand-off turns it away first, so a C(t) that counted it could never
// reach 95 %. C(t) = covered coverable cells / coverable cells; that is the
// trial's coverage (T95, stop condition). The whole-arena figure
// (covered arena cells / arena cells) is kept beside it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "analysis/samples.h"

namespace swarm::analysis {

struct CoverageOptions {
  double cell_m = 0.01;            // grid cell side
  double robot_radius_m = 0.035;   // e-puck body radius
  double max_gap_s = 0.5;          // longest truth gap swept across
  double series_period_s = 1.0;    // spacing of the C(t) series points
  double target = 0.95;            // C at which T_target (T95) is taken
  // Band along every wall left out of the coverable area (spec key
  // analysis.wall_clearance_mm; docs/design.md section 9, "Analysis definitions"). >= 0.
  double wall_clearance_m = 0.03;
  // Throws std::invalid_argument naming the field.
  void Validate() const;
};

struct CoveragePoint {
  double t_s = 0.0;       // trial time, s since START
  double coverage = 0.0;  // [0, 1]
};

class CoverageGrid {
 public:
  // Throws std::invalid_argument for bad options, an arena polygon with
  // fewer than 3 vertices or zero area, or a clearance that leaves no
  // coverable cell.
  CoverageGrid(const ArenaPolygon& arena, const CoverageOptions& options);

  // A valid truth pose of `subject` at trial time `t_ns` (mocap frame).
  // Samples of one subject must come in time order; samples at t < 0 (before
  // START) only set the subject's last pose. Out-of-order samples of one
  // subject are ignored.
  void Add(const std::string& subject, int64_t t_ns, double x_m, double y_m);
  // Appends the series' final point at `t_ns` (call at the end of the trial).
  void Finish(int64_t t_ns);

  // Fraction of the coverable area covered, [0, 1].
  double coverage() const;
  // Fraction of the whole arena covered (the clearance band included), [0, 1].
  double coverage_whole() const;
  // First trial time (s) at which coverage() >= target, nullopt if never.
  std::optional<double> t_target_s() const { return t_target_s_; }
  const std::vector<CoveragePoint>& series() const { return series_; }

  // Grid geometry and state (for maps): cell (i, j) has centre
  // (x0_m + (i + 0.5) cell_m, y0_m + (j + 0.5) cell_m); row-major, j * cols + i.
  int cols() const { return cols_; }
  int rows() const { return rows_; }
  double x0_m() const { return x0_m_; }
  double y0_m() const { return y0_m_; }
  double cell_m() const { return options_.cell_m; }
  bool InArena(int i, int j) const { return mask_[Index(i, j)] != kOutside; }
  // In the coverable area (InArena and outside the clearance band).
  bool Coverable(int i, int j) const { return mask_[Index(i, j)] == kCoverable; }
  bool Covered(int i, int j) const { return covered_[Index(i, j)] != 0; }
  double wall_clearance_m() const { return options_.wall_clearance_m; }
  size_t arena_cells() const { return arena_cells_; }
  size_t covered_cells() const { return covered_cells_; }  // of the whole arena
  size_t coverable_cells() const { return coverable_cells_; }
  size_t covered_coverable_cells() const { return covered_coverable_cells_; }

 private:
  // mask_ values.
  static constexpr uint8_t kOutside = 0, kBand = 1, kCoverable = 2;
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
  size_t coverable_cells_ = 0;
  size_t covered_coverable_cells_ = 0;
  std::unordered_map<std::string, Last> last_;
  std::vector<CoveragePoint> series_;
  int64_t last_series_t_ns_ = 0;
  bool have_series_ = false;
  std::optional<double> t_target_s_;
};

// True when a C(t) series never reached `target` and levelled off below it:
// over its last quarter (at least 60 s of trial time) C rose by less than
// 0.5 % of the area. Such a curve will not reach the target by running longer
// (a wall clearance smaller than the robots' real stand-off, an unreachable
// pocket of the arena); a curve still rising is just a short trial.
bool CoverageLevelsOffBelow(const std::vector<CoveragePoint>& series, double target);

// True when p lies inside the polygon (even-odd rule; boundary cases either way).
bool InsidePolygon(const std::vector<Point2>& polygon, double x_m, double y_m);
bool InsideArena(const ArenaPolygon& arena, double x_m, double y_m);
// Distance from p to the nearest wall: any edge of the outer polygon or of a hole.
double DistanceToWalls(const ArenaPolygon& arena, double x_m, double y_m);

}  // namespace swarm::analysis
