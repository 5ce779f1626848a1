// What leader_planner and approach both read of the world: the `walls` parameter (the field's
// walls as boxes to keep the robot's footprint off, read as the nmpfc's `walls`) and the disc and
// box obstacles of their inputs.
#pragma once

#include <optional>
#include <vector>

#include "components/leader_planner/obstacle_map.h"
#include "components/msgs/boxes.h"
#include "components/msgs/world.h"
#include "framework/core/component.h"
#include "framework/core/context.h"

namespace cohort {

/// Declares `walls` ([x_min, y_min, x_max, y_max] [m], or [] for none) and returns the walls as
/// boxes just outside that rectangle, and the rectangle itself in `field` when given; reports a
/// malformed value as a problem of `walls`.
std::vector<planner::BoxObstacle> walls_param(Builder& b, std::optional<planner::Rect>* field = nullptr);

/// Adds the discs and boxes (either may be null) to `map`. An entry with a non-finite value or a
/// negative size is left out and counted as the warning `warning` (a string literal, as
/// Context::warn wants), so bad input cannot reach libccd or OMPL.
void add_obstacles(planner::ObstacleMap& map, const msgs::Obstacles* discs, const msgs::Boxes* boxes,
                   Context& ctx, const char* warning);

}  // namespace cohort
