// Robot state and command messages.
#pragma once

#include <cstdint>

#include "components/msgs/geometry.h"
#include "framework/core/msg.h"

namespace cohort::msgs {

/// Most robots a team message carries.
inline constexpr std::size_t kMaxRobots = 16;

/// One robot's state as its localisation (or the plant) reports it.
struct RobotState {
  std::int32_t id = 0;  ///< robot id, 1-based as in the paper
  Pose2 pose;           ///< world pose
  Twist2 velocity;      ///< world-frame velocity
  double stamp = 0;     ///< time of the measurement [s]
  COHORT_MESSAGE("cohort::msgs::RobotState", id, pose, velocity, stamp)
  bool operator==(const RobotState& o) const {
    return id == o.id && pose == o.pose && velocity == o.velocity && stamp == o.stamp;
  }
};

/// The states of every robot of a team.
struct TeamStates {
  Bounded<RobotState, kMaxRobots> robots;
  COHORT_MESSAGE("cohort::msgs::TeamStates", robots)
  /// The entry of robot `id`, or nullptr.
  const RobotState* find(std::int32_t id) const {
    for (const auto& r : robots)
      if (r.id == id) return &r;
    return nullptr;
  }
};

/// A velocity command in the robot's body frame (eq. 4): forward, normal (left) and turn rate.
struct BodyVelocity {
  std::int32_t id = 0;  ///< robot the command is for
  double v = 0;         ///< forward speed [m/s]
  double vn = 0;        ///< sideways speed, positive to the left [m/s]
  double w = 0;         ///< turn rate, counter-clockwise [rad/s]
  COHORT_MESSAGE("cohort::msgs::BodyVelocity", id, v, vn, w)
};

/// Commands for several robots, as the plant takes them.
struct TeamCommands {
  Bounded<BodyVelocity, kMaxRobots> commands;
  COHORT_MESSAGE("cohort::msgs::TeamCommands", commands)
};

}  // namespace cohort::msgs
