// Static box obstacles, beside the discs of world.h (Obstacles carries discs only).
#pragma once

#include "components/msgs/geometry.h"
#include "components/msgs/world.h"
#include "framework/core/msg.h"

namespace cohort::msgs {

/// A static rectangular obstacle.
struct Box {
  Vec2 center;        ///< [m]
  double size_x = 0;  ///< full length along its own x axis [m]
  double size_y = 0;  ///< full length along its own y axis [m]
  double theta = 0;   ///< yaw of its own x axis [rad]
  COHORT_MESSAGE("cohort::msgs::Box", center, size_x, size_y, theta)
};

/// The static boxes of the world.
struct Boxes {
  /// Not named `boxes`: IDL identifiers are case-insensitive, and idlc refuses a member named
  /// as its struct.
  Bounded<Box, kMaxObstacles> items;
  COHORT_MESSAGE("cohort::msgs::Boxes", items)
};

}  // namespace cohort::msgs
