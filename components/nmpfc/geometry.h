// Planar helpers shared by the NMPFC algorithm: vector aliases, rotations and angle wrap.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "components/geometry/point.h"

namespace cohort::nmpfc {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

inline constexpr double kPi = 3.14159265358979323846;

/// The paper's delta(): an angle difference wrapped into (-pi, pi] [rad].
inline double wrap_angle(double a) {
  if (a > -kPi && a <= kPi) return a;
  a = std::remainder(a, 2.0 * kPi);  // in [-pi, pi]
  return a <= -kPi ? a + 2.0 * kPi : a;
}

/// delta(a, b) of (18c)/(19b): a - b wrapped into (-pi, pi] [rad].
inline double angle_diff(double a, double b) {
  return wrap_angle(a - b);
}

/// v rotated by +90 degrees (counter-clockwise).
inline Vec2 rot90(const Vec2& v) {
  return Vec2(-v.y(), v.x());
}

/// v rotated by an angle with the given cosine and sine.
inline Vec2 rotate(const Vec2& v, double c, double s) {
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

/// v rotated by -angle (world to body frame when angle is the heading).
inline Vec2 unrotate(const Vec2& v, double c, double s) {
  return Vec2(c * v.x() + s * v.y(), -s * v.x() + c * v.y());
}

/// 2D cross product a x b (z component).
inline double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Determinant of a 2x2 matrix (without pulling in Eigen's LU module).
inline double det2(const Mat2& m) {
  return m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
}

/// A point of components/geometry as a vector [m].
inline Vec2 vec(const geom::Point& p) {
  return Vec2(p.x, p.y);
}

inline bool finite(const Vec2& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y());
}

}  // namespace cohort::nmpfc
