// The static obstacles the robots keep off, one definition for every algorithm library that plans
// or optimises around them (nmpfc, leader_planner): discs and rotated boxes, as the plant has them
// and publishes them (msgs::Obstacles, msgs::Boxes); components/msgs/world_reading.h reads those.
// In components/geometry, not components/msgs: the algorithm libraries include no messages.
#pragma once

#include "components/geometry/point.h"

namespace cohort::geom {

/// A disc obstacle.
struct Disc {
  Point center;       ///< [m]
  double radius = 0;  ///< [m]
};

/// A rectangle obstacle, rotated by yaw about its centre.
struct Box {
  Point center;       ///< [m]
  double half_x = 0;  ///< half length along its own x axis [m]
  double half_y = 0;  ///< half length along its own y axis [m]
  double yaw = 0;     ///< rotation of its x axis from the world x axis [rad]
};

}  // namespace cohort::geom
