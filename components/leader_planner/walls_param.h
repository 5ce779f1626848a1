// The `walls` parameter shared by leader_planner and approach: the field's walls as boxes to
// keep the robot's footprint off, read the same way as the nmpfc's `walls`.
#pragma once

#include <vector>

#include "components/leader_planner/obstacle_map.h"
#include "framework/core/component.h"

namespace cohort {

/// Declares `walls` ([x_min, y_min, x_max, y_max] [m], or [] for none) and returns the walls as
/// boxes just outside that rectangle; reports a malformed value as a problem of `walls`.
std::vector<planner::BoxObstacle> walls_param(Builder& b);

}  // namespace cohort
