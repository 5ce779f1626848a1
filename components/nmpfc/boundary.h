// Distances from a predicted robot position to the static boxes and walls of (18f)/(19e), with
// their gradients, so the obstacle term treats them as it treats discs: by the distance from the
// robot's centre to the obstacle's edge (eq. 14 for discs).
#pragma once

#include <array>

#include "components/nmpfc/geometry.h"

namespace cohort::nmpfc {

/// A static rectangular obstacle.
struct BoxObstacle {
  Vec2 center = Vec2::Zero();  ///< [m]
  double half_x = 0;           ///< half its length along its own x axis [m]
  double half_y = 0;           ///< half its length along its own y axis [m]
  double cos_yaw = 1;          ///< cos of the yaw of its own x axis
  double sin_yaw = 0;          ///< sin of it
};

/// One straight wall, seen as the half-plane it bounds: the free side is normal . p > offset.
struct Wall {
  Vec2 normal = Vec2(1, 0);  ///< unit normal pointing into the free side
  double offset = 0;         ///< [m]
};

/// A distance to an edge and its gradient with respect to the robot position.
struct EdgeDistance {
  double distance = 0;           ///< [m], negative inside the obstacle (or beyond the wall)
  Vec2 gradient = Vec2::Zero();  ///< d distance / d position: a unit vector (zero only at a box's centre)
};

/// Box from its centre [m], full sizes [m] and yaw [rad] (the msgs::Box convention).
BoxObstacle make_box(const Vec2& center, double size_x, double size_y, double yaw);

/// Signed distance from p to the box's edge: outside, to the nearest point of the rectangle;
/// inside, minus the distance to the nearest side.
EdgeDistance box_distance(const BoxObstacle& box, const Vec2& p);

/// Signed distance from p to the wall line (positive on the free side).
EdgeDistance wall_distance(const Wall& wall, const Vec2& p);

/// The four walls around the field [x_min, x_max] x [y_min, y_max] [m], free side inside.
std::array<Wall, 4> field_walls(double x_min, double y_min, double x_max, double y_max);

}  // namespace cohort::nmpfc
