// The prediction models of the paper, section 2.1: omnidirectional robot kinematics (eq. 3-4),
// the target with rolling friction (eq. 5-7) and the relative geometry (eq. 8-14).
#pragma once

#include "components/nmpfc/geometry.h"

namespace cohort::nmpfc {

/// A robot pose in the world frame.
struct Pose {
  double x = 0;      ///< [m]
  double y = 0;      ///< [m]
  double theta = 0;  ///< heading, counter-clockwise from +x [rad]
  Vec2 position() const { return Vec2(x, y); }
};

/// A command in the robot's body frame, U = [v_ref, vn_ref, w_ref] of eq. 4.
struct BodyCmd {
  double v = 0;   ///< forward speed [m/s]
  double vn = 0;  ///< sideways speed, positive to the left [m/s]
  double w = 0;   ///< turn rate, counter-clockwise [rad/s]
};

/// Eq. 4: the body-frame command rotated into a world-frame velocity at heading theta [m/s].
Vec2 world_velocity(const BodyCmd& u, double theta);

/// A world-frame velocity expressed in the body frame at heading theta (inverse of eq. 4).
BodyCmd body_command(const Vec2& world_velocity, double w, double theta);

/// Eq. 3 with eq. 4, one step of length T [s]. As printed, the rotation uses the heading of the
/// new step, theta(k) = theta(k-1) + T w(k), which is known before the position is updated.
Pose step_pose(const Pose& p, const BodyCmd& u, double T);

/// A point target (the ball): position and velocity in the world frame (eq. 5).
struct TargetState {
  Vec2 position = Vec2::Zero();  ///< [m]
  Vec2 velocity = Vec2::Zero();  ///< [m/s]
};

/// Eq. 6-7, one step: the velocity decays by the friction coefficient b_fc (1 = constant
/// velocity), then the position moves with the new velocity.
TargetState step_target(const TargetState& t, double b_fc, double T);

/// Eq. 8: the target's velocity unit vector; zero when the target is (almost) at rest.
Vec2 velocity_direction(const Vec2& velocity, double min_speed = 1e-9);

/// Eq. 9-10: the target relative to the robot, target minus robot [m].
inline Vec2 target_relative(const Vec2& target, const Vec2& robot) {
  return target - robot;
}

/// Eq. 11: unit vector from the robot towards the target; zero at zero distance.
Vec2 target_direction(const Vec2& target, const Vec2& robot);

/// Eq. 12: bearing of the target seen from the robot, in the world frame [rad].
double target_bearing(const Vec2& target, const Vec2& robot);

/// Eq. 13 and 14: a robot relative to a mate or an obstacle, robot minus other [m].
inline Vec2 relative_to(const Vec2& robot, const Vec2& other) {
  return robot - other;
}

}  // namespace cohort::nmpfc
