// Planar helpers for the planner's algorithm code: the shared point of components/geometry,
// polylines and rectangles (no framework types, so the algorithm library stays testable and
// benchmarkable alone).
#pragma once

#include <cmath>
#include <vector>

#include "components/geometry/point.h"

namespace cohort::planner {

/// A point or vector in the world plane [m]: the shared geom::Point, with its arithmetic.
using P2 = geom::Point;
using geom::cross;
using geom::dist;
using geom::dot;
using geom::norm;

/// A polyline [m].
using Polyline = std::vector<P2>;

/// An axis-aligned rectangle [m].
struct Rect {
  P2 min;
  P2 max;
  double width() const { return max.x - min.x; }
  double height() const { return max.y - min.y; }
  bool contains(P2 p) const { return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y; }
  bool operator==(const Rect& o) const {
    return min.x == o.min.x && min.y == o.min.y && max.x == o.max.x && max.y == o.max.y;
  }
  bool operator!=(const Rect& o) const { return !(*this == o); }
};

/// Length of a polyline [m].
inline double length(const Polyline& p) {
  double s = 0;
  for (std::size_t i = 1; i < p.size(); ++i) s += dist(p[i - 1], p[i]);
  return s;
}

/// Distance from p to the segment a-b [m].
inline double segment_distance(P2 p, P2 a, P2 b) {
  const P2 ab = b - a;
  const double l2 = dot(ab, ab);
  const double t = l2 > 0 ? std::fmin(1.0, std::fmax(0.0, dot(p - a, ab) / l2)) : 0.0;
  return dist(p, a + t * ab);
}

}  // namespace cohort::planner
