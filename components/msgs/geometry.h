// Planar geometry messages shared by the components.
#pragma once

#include "framework/core/msg.h"

namespace cohort::msgs {

/// A point or vector in the world frame.
struct Vec2 {
  double x = 0;  ///< [m] or [m/s]
  double y = 0;  ///< [m] or [m/s]
  COHORT_MESSAGE("cohort::msgs::Vec2", x, y)
  bool operator==(const Vec2& o) const { return x == o.x && y == o.y; }
};

/// A planar pose in the world frame.
struct Pose2 {
  double x = 0;      ///< [m]
  double y = 0;      ///< [m]
  double theta = 0;  ///< heading, counter-clockwise from +x [rad]
  COHORT_MESSAGE("cohort::msgs::Pose2", x, y, theta)
  bool operator==(const Pose2& o) const { return x == o.x && y == o.y && theta == o.theta; }
};

/// A planar velocity in the world frame.
struct Twist2 {
  double vx = 0;  ///< [m/s]
  double vy = 0;  ///< [m/s]
  double w = 0;   ///< yaw rate [rad/s]
  COHORT_MESSAGE("cohort::msgs::Twist2", vx, vy, w)
  bool operator==(const Twist2& o) const { return vx == o.vx && vy == o.vy && w == o.w; }
};

/// A symmetric 2x2 covariance in the world frame.
struct Cov2 {
  double xx = 0;  ///< [m^2]
  double xy = 0;  ///< [m^2]
  double yy = 0;  ///< [m^2]
  COHORT_MESSAGE("cohort::msgs::Cov2", xx, xy, yy)
  bool operator==(const Cov2& o) const { return xx == o.xx && xy == o.xy && yy == o.yy; }
};

}  // namespace cohort::msgs
