// Planar geometry for the simulated world: vectors, segments, ray casts.
//
// Everything is in the world (arena / mocap) frame, metres. Header-only and
// inline: these run in the inner loop of the IR ray casts. Vec2 is the
// simulator's arithmetic vector; points as plain data (a spec's polygons,
// the analysis's) are common/geometry.h's Point2, made Vec2 once where the
// arena is built (ToPolygon, arena.h).
#pragma once

#include <cmath>
#include <limits>

namespace swarm::sim {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
  bool operator==(const Vec2&) const = default;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double Dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double Cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double Norm2(Vec2 a) { return Dot(a, a); }
inline double Norm(Vec2 a) { return std::sqrt(Norm2(a)); }

// A wall segment from a to b.
struct Segment {
  Vec2 a;
  Vec2 b;
};

inline constexpr double kNoHit = std::numeric_limits<double>::infinity();

// Closest point of segment s to p.
inline Vec2 ClosestPointOnSegment(const Segment& s, Vec2 p) {
  const Vec2 ab = s.b - s.a;
  const double len2 = Norm2(ab);
  double t = len2 > 0.0 ? Dot(p - s.a, ab) / len2 : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return s.a + t * ab;
}

inline double DistanceToSegment2(const Segment& s, Vec2 p) {
  return Norm2(p - ClosestPointOnSegment(s, p));
}

// Ray casts. Both are written as straight-line arithmetic and selects (no
// branches): the IR casts run them on a robot's 8 rays side by side, where
// the compiler turns them into vector code (sim_agents/CMakeLists.txt allows
// that with -fno-trapping-math) and hit or miss, unpredictable per ray,
// costs no mispredicted branch.

// Distance along the ray o + t d (|d| = 1, t >= 0) to segment s, or kNoHit.
// A ray parallel to the segment (grazing) sees nothing: t is then infinite
// or NaN.
inline double RaySegment(Vec2 o, Vec2 d, const Segment& s) {
  const Vec2 e = s.b - s.a;
  const double denom = Cross(d, e);
  const Vec2 w = s.a - o;
  const double t = Cross(w, e) / denom;
  // 0 <= u <= 1 along the segment, u = un / denom, tested without a second
  // division: on un and denom times sign(denom) (exact).
  const double sg = denom < 0.0 ? -1.0 : 1.0;
  const double uns = sg * Cross(w, d);
  double hit = t >= 0.0 ? t : kNoHit;
  hit = uns >= 0.0 ? hit : kNoHit;
  return uns <= sg * denom ? hit : kNoHit;
}

// Distance along the ray o + t d (|d| = 1, t >= 0) to the circle (c, r), or
// kNoHit. A ray starting inside the circle hits at t = 0.
inline double RayCircle(Vec2 o, Vec2 d, Vec2 c, double r) {
  const Vec2 co = c - o;
  const double ahead = Dot(co, d);          // distance to the closest approach
  const double inside = r * r - Norm2(co);  // > 0: o is inside
  const double disc = ahead * ahead + inside;
  double hit = ahead - std::sqrt(disc >= 0.0 ? disc : 0.0);
  hit = ahead >= 0.0 ? hit : kNoHit;  // pointing away
  hit = disc >= 0.0 ? hit : kNoHit;   // passing by
  return inside >= 0.0 ? 0.0 : hit;
}

// True if segments p1-p2 and q1-q2 properly intersect or touch.
inline bool SegmentsIntersect(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2) {
  const double d1 = Cross(q2 - q1, p1 - q1);
  const double d2 = Cross(q2 - q1, p2 - q1);
  const double d3 = Cross(p2 - p1, q1 - p1);
  const double d4 = Cross(p2 - p1, q2 - p1);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  auto on = [](Vec2 a, Vec2 b, Vec2 p, double d) {
    return d == 0.0 && p.x >= std::fmin(a.x, b.x) && p.x <= std::fmax(a.x, b.x) &&
           p.y >= std::fmin(a.y, b.y) && p.y <= std::fmax(a.y, b.y);
  };
  return on(q1, q2, p1, d1) || on(q1, q2, p2, d2) || on(p1, p2, q1, d3) || on(p1, p2, q2, d4);
}

}  // namespace swarm::sim
