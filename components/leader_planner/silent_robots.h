// Robots that stopped publishing, as obstacles for the searching leader.
//
// The followers move out of the leader's way (their NMPFC avoids mates), so the planner ignores
// live robots. A robot whose state stopped advancing is another matter: it has most likely
// stopped where it was last heard (its controllers are silent too, and the plant halts a robot
// without commands), so the planner plans around its last known position. The same rule as the
// mode switch's: silent once its newest stamp is `silent_after` old (a robot missing from the
// team message keeps its old stamp), as heard on this robot's clock.
#pragma once

#include <cstdint>
#include <vector>

#include "components/leader_planner/plane.h"

namespace cohort::planner {

/// What is known of one team member.
struct HeardRobot {
  std::int32_t id = 0;
  double stamp = 0;  ///< newest state stamp [s]
  double heard = 0;  ///< when that stamp was first seen [s]
  P2 position;       ///< last known position [m]
};

/// Records one member's state heard at `now` [s].
void hear(std::vector<HeardRobot>& robots, std::int32_t id, double stamp, P2 position, double now);

/// Positions of the members other than `self` whose stamp has not advanced for `silent_after` [s].
std::vector<P2> silent_positions(const std::vector<HeardRobot>& robots, std::int32_t self, double now,
                                 double silent_after);

}  // namespace cohort::planner
