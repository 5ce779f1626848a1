// Target (ball) truth, observations and estimates.
#pragma once

#include <cstdint>

#include "components/msgs/geometry.h"
#include "framework/core/msg.h"

namespace cohort::msgs {

/// The ball as the simulator knows it.
struct BallTruth {
  bool present = true;  ///< false while the ball is removed from the field
  Vec2 position;        ///< [m]
  Vec2 velocity;        ///< [m/s]
  double stamp = 0;     ///< [s]
  COHORT_MESSAGE("cohort::msgs::BallTruth", present, position, velocity, stamp)
};

/// One robot's observation of the target (eq. 15-17).
struct Observation {
  std::int32_t robot_id = 0;
  bool visible = false;  ///< false: no detection this frame
  double d = 0;          ///< distance to the target [m]
  double phi = 0;        ///< bearing from the robot's +x axis [rad]
  Vec2 position;         ///< observed target position in the world frame [m]
  Cov2 covariance;       ///< world-frame covariance of `position` [m^2]
  double stamp = 0;      ///< [s]
  COHORT_MESSAGE("cohort::msgs::Observation", robot_id, visible, d, phi, position, covariance, stamp)
};

/// A robot's estimate of the target, fused from the team's observations.
struct TargetEstimate {
  std::int32_t robot_id = 0;   ///< robot that made the estimate
  bool visible = false;        ///< some robot saw the target recently
  Vec2 position;               ///< [m]
  Vec2 velocity;               ///< [m/s]
  Cov2 covariance;             ///< position covariance [m^2]
  double time_since_seen = 0;  ///< since the last accepted observation [s]
  std::int32_t observers = 0;  ///< observations fused at the last update
  double stamp = 0;            ///< [s]
  COHORT_MESSAGE("cohort::msgs::TargetEstimate", robot_id, visible, position, velocity, covariance,
                 time_since_seen, observers, stamp)
};

}  // namespace cohort::msgs
