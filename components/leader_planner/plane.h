// Planar points and small vector helpers for the planner's algorithm code (no framework types,
// so the algorithm library stays testable and benchmarkable alone).
#pragma once

#include <cmath>
#include <vector>

namespace cohort::planner {

/// A point or vector in the world plane [m].
struct P2 {
  double x = 0;
  double y = 0;
};

inline P2 operator+(P2 a, P2 b) {
  return {a.x + b.x, a.y + b.y};
}
inline P2 operator-(P2 a, P2 b) {
  return {a.x - b.x, a.y - b.y};
}
inline P2 operator*(double k, P2 a) {
  return {k * a.x, k * a.y};
}
inline double dot(P2 a, P2 b) {
  return a.x * b.x + a.y * b.y;
}
inline double cross(P2 a, P2 b) {
  return a.x * b.y - a.y * b.x;
}
inline double norm(P2 a) {
  return std::hypot(a.x, a.y);
}
inline double dist(P2 a, P2 b) {
  return norm(a - b);
}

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
