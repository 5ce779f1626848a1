// Robots that stopped publishing, as obstacles for the searching leader.
//
// The followers move out of the leader's way (their NMPFC avoids mates), so the planner ignores
// live robots. A robot whose state stopped advancing is another matter: its controllers are most
// likely silent too, so it stops after its watchdog (the plant's command timeout) and braking,
// having gone on with its last command meanwhile, turning included. The planner plans around
// every place it can have reached: a disc about where it was last heard, grown by its last speed
// times `coast` seconds. The same
// rule as the mode switch's: silent once its newest stamp is `silent_after` old (a robot missing
// from the team message keeps its old stamp), as heard on this robot's clock.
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
  P2 velocity;       ///< last known velocity [m/s]
};

/// Where a silent robot may be: within `reach` of where it was last heard.
struct SilentReach {
  P2 center;         ///< last known position [m]
  double reach = 0;  ///< its last speed times `coast` [m]
};

/// Records one member's state heard at `now` [s].
void hear(std::vector<HeardRobot>& robots, std::int32_t id, double stamp, P2 position, P2 velocity,
          double now);

/// Where the members other than `self` whose stamp has not advanced for `silent_after` [s] may
/// be, given `coast` [s] of motion after they were last heard.
std::vector<SilentReach> silent_reaches(const std::vector<HeardRobot>& robots, std::int32_t self, double now,
                                        double silent_after, double coast);

}  // namespace cohort::planner
