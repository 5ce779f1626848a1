// A point of the world plane and its vector arithmetic, in plain doubles: the point of the
// obstacle shapes (obstacles.h) and of the leader planner's algorithm code.
#pragma once

#include <cmath>

namespace cohort::geom {

/// A point or vector in the world plane [m].
struct Point {
  double x = 0;
  double y = 0;
};

inline Point operator+(Point a, Point b) {
  return {a.x + b.x, a.y + b.y};
}
inline Point operator-(Point a, Point b) {
  return {a.x - b.x, a.y - b.y};
}
inline Point operator*(double k, Point a) {
  return {k * a.x, k * a.y};
}
inline double dot(Point a, Point b) {
  return a.x * b.x + a.y * b.y;
}
inline double cross(Point a, Point b) {
  return a.x * b.y - a.y * b.x;
}
inline double norm(Point a) {
  return std::hypot(a.x, a.y);
}
inline double dist(Point a, Point b) {
  return norm(a - b);
}

}  // namespace cohort::geom
