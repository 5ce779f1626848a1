#include "components/nmpfc/models.h"

#include <cmath>

namespace cohort::nmpfc {

Vec2 world_velocity(const BodyCmd& u, double theta) {
  return rotate(Vec2(u.v, u.vn), std::cos(theta), std::sin(theta));
}

BodyCmd body_command(const Vec2& world_velocity, double w, double theta) {
  const Vec2 b = unrotate(world_velocity, std::cos(theta), std::sin(theta));
  return BodyCmd{b.x(), b.y(), w};
}

Pose step_pose(const Pose& p, const BodyCmd& u, double T) {
  Pose n;
  n.theta = p.theta + T * u.w;
  const Vec2 v = world_velocity(u, n.theta);
  n.x = p.x + T * v.x();
  n.y = p.y + T * v.y();
  return n;
}

TargetState step_target(const TargetState& t, double b_fc, double T) {
  TargetState n;
  n.velocity = t.velocity * b_fc;
  n.position = t.position + T * n.velocity;
  return n;
}

Vec2 velocity_direction(const Vec2& velocity, double min_speed) {
  const double s = velocity.norm();
  return s > min_speed ? Vec2(velocity / s) : Vec2::Zero();
}

Vec2 target_direction(const Vec2& target, const Vec2& robot) {
  const Vec2 r = target - robot;
  const double d = r.norm();
  return d > 0 ? Vec2(r / d) : Vec2::Zero();
}

double target_bearing(const Vec2& target, const Vec2& robot) {
  const Vec2 r = target - robot;
  return std::atan2(r.y(), r.x());
}

}  // namespace cohort::nmpfc
