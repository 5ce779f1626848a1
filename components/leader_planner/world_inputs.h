// What leader_planner and approach both make of the shared world reading
// (components/msgs/world_reading.h): the field's walls as boxes to keep the robot's footprint
// off, and the usable disc and box obstacles of their inputs in the obstacle map.
#pragma once

#include <optional>
#include <vector>

#include "components/leader_planner/obstacle_map.h"
#include "components/msgs/world_reading.h"

namespace cohort {

/// Declares `walls` (msgs::walls_param) and returns the walls as boxes just outside the field,
/// and the field itself in `field` when given.
std::vector<planner::BoxObstacle> walls_param(Builder& b, std::optional<planner::Rect>* field = nullptr);

/// The planner's box of a message box.
planner::BoxObstacle box_obstacle(const msgs::Box& b);

/// Adds the usable discs and boxes (either input may be null) to `map`; a bad entry is left out and
/// counted as the warning `warning` (msgs::usable_obstacles).
void add_obstacles(planner::ObstacleMap& map, const msgs::Obstacles* discs, const msgs::Boxes* boxes,
                   Context& ctx, const char* warning);

}  // namespace cohort
