// Search paths: the leader planner's output and the area it searches.
#pragma once

#include <cstdint>

#include "components/msgs/geometry.h"
#include "framework/core/msg.h"

namespace cohort::msgs {

/// Most waypoints a path carries; a path covers only the next few legs of the search pattern,
/// so this bounds the message size, not the search.
inline constexpr std::size_t kMaxPathPoints = 64;

/// A collision-free polyline for one robot to follow, starting near where it was planned.
struct Path {
  std::int32_t robot_id = 0;             ///< robot the path is for
  std::uint32_t revision = 0;            ///< increases with every replan, so a follower knows to restart
  Bounded<Vec2, kMaxPathPoints> points;  ///< vertices in the world frame [m]
  double stamp = 0;                      ///< planning time [s]
  COHORT_MESSAGE("cohort::msgs::Path", robot_id, revision, points, stamp)
};

/// The search pattern point a planner is heading for now.
struct Waypoint {
  std::int32_t robot_id = 0;
  Vec2 position;            ///< [m]
  std::int32_t index = 0;   ///< position in the search pattern, counting from 0
  std::int32_t count = 0;   ///< points in the pattern
  std::uint32_t sweep = 0;  ///< completed passes over the whole area
  double stamp = 0;         ///< [s]
  COHORT_MESSAGE("cohort::msgs::Waypoint", robot_id, position, index, count, sweep, stamp)
};

/// A robot's way to the target round what blocks the straight line to it (the `approach`
/// component): while `active`, head for `waypoint`; otherwise the line is clear, no detour.
struct Detour {
  std::int32_t robot_id = 0;   ///< whose detour: the nmpfc of this robot takes it
  bool active = false;         ///< the straight line to the target is blocked: follow the detour
  Vec2 waypoint;               ///< next point of the collision-free path to the target [m]
  Vec2 goal;                   ///< where the path ends: the target, or the free point nearest it [m]
  std::uint32_t revision = 0;  ///< increases with every replan
  double stamp = 0;            ///< [s]
  COHORT_MESSAGE("cohort::msgs::Detour", robot_id, active, waypoint, goal, revision, stamp)
};

/// An axis-aligned rectangle to search, for changing the area while running.
struct SearchArea {
  Vec2 min;  ///< lower-left corner [m]
  Vec2 max;  ///< upper-right corner [m]
  COHORT_MESSAGE("cohort::msgs::SearchArea", min, max)
};

}  // namespace cohort::msgs
