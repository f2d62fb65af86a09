// Plane geometry as plain data: a point, a polygon with holes, and the shape
// of an arena as a trial spec gives it. The one home of these types for the
// spec loader, the analysis and the simulator (whose arithmetic vector,
// sim::Vec2 in sim_agents/geometry.h, is made from a Point2 at its edge).
//
// Units: metres and radians. Frame: the one the owner names; an arena and
// its polygons are in the mocap (arena) frame, right-handed, angles
// counter-clockwise from +x. Header only, no project includes.
#pragma once

#include <vector>

namespace swarm {

// A point in the plane.
struct Point2 {
  double x_m = 0.0;  // along the frame's x axis, m
  double y_m = 0.0;  // along the frame's y axis, m
  bool operator==(const Point2&) const = default;
};

// A simple polygon (either winding) minus optional holes inside it: the
// arena floor that the analysis measures coverage on, and the log's
// arena_json {"outer":[[x,y],...],"holes":[[[x,y],...],...]}.
struct PolygonWithHoles {
  std::vector<Point2> vertices;            // outer boundary
  std::vector<std::vector<Point2>> holes;  // each a simple polygon inside the outer one

  // The axis-aligned rectangle [x_min, x_max] x [y_min, y_max], no holes.
  static PolygonWithHoles Rectangle(double x_min_m, double y_min_m, double x_max_m, double y_max_m) {
    return {{{x_min_m, y_min_m}, {x_max_m, y_min_m}, {x_max_m, y_max_m}, {x_min_m, y_max_m}}, {}};
  }
};

// What an arena is, before anything is built from it: a rectangle, a dead
// end or a polygon, with obstacles inside for every kind. The simulator
// turns it into walls (sim::BuildArena, which also says which values are
// valid); the spec loader fills it from `arena:` (ground_station/README.md).
struct ArenaShape {
  enum class Kind { kRectangle, kDeadEnd, kPolygon };
  Kind kind = Kind::kRectangle;

  // kRectangle: [0, width_m] x [0, height_m].
  double width_m = 1.5;
  double height_m = 1.0;

  // kDeadEnd (thesis Figure 4-3, Table 4-4), axis y = 0 in both variants.
  // The corner (dead_end_wedge false; sim::Arena::DeadEndCorner, the
  // thesis's shape): a corner at the origin whose two walls of wall_length_m
  // are each tilted theta_rad from a flat end wall across +x (an opening of
  // 180 deg - 2 theta), closed by a room reaching back_m behind them.
  // The wedge (true; sim::Arena::DeadEnd): an entry corridor mouth_width_m
  // wide along +x over [-entry_length_m, 0], then two walls converging at
  // the full angle theta_rad over [0, depth_m].
  bool dead_end_wedge = false;
  double theta_rad = 0.0;        // the spec's key is arena.theta_deg (or theta_rad)
  double wall_length_m = 1.0;    // corner
  double back_m = 0.5;           // corner
  double mouth_width_m = 0.25;   // wedge
  double depth_m = 0.30;         // wedge
  double entry_length_m = 0.50;  // wedge

  // kPolygon: the outer boundary, either winding. The other kinds do not
  // read it (spec::Arena keeps their expanded polygon here).
  std::vector<Point2> outer;
  // Obstacles inside the arena, every kind: the holes of its floor.
  std::vector<std::vector<Point2>> obstacles;
};

}  // namespace swarm
