// The arena: a simple polygon (the outer boundary) with optional inner
// obstacle polygons, all walls the robots can touch and the IR can see.
//
// Frame: the world (mocap) frame, metres. Polygons may be given in either
// winding; the free space is inside the outer polygon and outside every
// obstacle.
#pragma once

#include <string>
#include <vector>

#include "common/geometry.h"
#include "sim_agents/geometry.h"

namespace swarm::sim {

using Polygon = std::vector<Vec2>;

// A plain polygon (common/geometry.h, as a spec gives it) in the simulator's
// vectors: the same coordinates, world frame, metres.
Polygon ToPolygon(const std::vector<Point2>& points);

class Arena {
 public:
  // Throws std::invalid_argument (message starting with `field`) if a polygon
  // has fewer than 3 vertices, zero area, crosses itself or another polygon,
  // or an obstacle lies outside the outer polygon.
  Arena(Polygon outer, std::vector<Polygon> obstacles, const std::string& field = "arena");

  // Axis-aligned rectangle [0, width] x [0, height].
  static Arena Rectangle(double width_m, double height_m);

  // The dead end of thesis Figure 4-3 / Table 4-4: a straight entry corridor
  // of width `mouth_width_m` along +x over x in [-entry_length_m, 0], followed
  // by the dead end over x in [0, depth_m] whose two side walls converge with
  // the full angle `theta_rad` between them (each wall tilted theta/2 towards
  // the axis). theta = 0 is a flat-ended corridor; where the walls meet before
  // depth_m the dead end ends in a vertex, otherwise in a flat end wall.
  // The corridor axis is y = 0.
  static Arena DeadEnd(double theta_rad, double mouth_width_m, double depth_m, double entry_length_m);

  // The dead end as the thesis builds it (Figure 4-3, §4.2.3: at theta = 0 the
  // robot meets "an obstacle ahead"): a corner at the origin whose two walls,
  // each `wall_length_m` long, are each tilted theta from a flat end wall
  // across +x, so their opening is 180 - 2 theta; the room behind them is
  // closed by a rectangle reaching `back_m` behind the walls' far ends. The
  // corner's axis is y = 0, the robot comes from -x.
  static Arena DeadEndCorner(double theta_rad, double wall_length_m, double back_m);

  const Polygon& outer() const { return outer_; }
  const std::vector<Polygon>& obstacles() const { return obstacles_; }
  const std::vector<Segment>& walls() const { return walls_; }
  Vec2 min() const { return min_; }
  Vec2 max() const { return max_; }
  double free_area_m2() const { return free_area_m2_; }

  // Free space test (inside the outer polygon, outside every obstacle).
  bool Contains(Vec2 p) const;
  // Distance from p to the nearest wall, metres.
  double WallDistance(Vec2 p) const;

 private:
  Polygon outer_;
  std::vector<Polygon> obstacles_;
  std::vector<Segment> walls_;
  Vec2 min_;
  Vec2 max_;
  double free_area_m2_ = 0.0;
};

// Signed area (> 0 counter-clockwise) and point-in-polygon (even-odd).
double SignedArea(const Polygon& polygon);
bool PointInPolygon(const Polygon& polygon, Vec2 p);

}  // namespace swarm::sim
