#include "components/nmpfc/side.h"

#include <algorithm>
#include <cmath>

namespace cohort::nmpfc {

namespace {

// Points checked along an arc, at most this far apart [rad].
constexpr double kArcStep = 5.0 * kPi / 180.0;

// The mate at the centre: the leader, which the component also passes as a mate [m].
constexpr double kLeaderAsMate = 1e-3;

// True when no mate (the leader excepted) comes within D_M of the arc at D_val round the
// leader from the angle `from` to `to` (from behind, counterclockwise positive), and no
// obstacle's edge within d_close_o.
bool arc_is_free(const CostSettings& c, const Problem& p, double from, double to) {
  const Vec2 centre = p.center.position;
  const Vec2 behind = -velocity_direction(p.center.velocity);
  const int n = 1 + static_cast<int>(std::ceil(std::fabs(to - from) / kArcStep));
  for (int k = 0; k <= n; ++k) {
    const double a = from + (to - from) * k / n;
    const Vec2 q = centre + c.d_val * rotate(behind, std::cos(a), std::sin(a));
    for (int j = 0; j < p.n_mates; ++j) {
      const Vec2& m = p.mates[j].position;
      if ((m - centre).norm() > kLeaderAsMate && (m - q).norm() < c.d_m) return false;
    }
    for (int l = 0; l < p.n_obstacles; ++l)
      if ((vec(p.obstacles[l].center) - q).norm() - p.obstacles[l].radius < c.d_close_o) return false;
    for (int l = 0; l < p.n_boxes; ++l)
      if (box_distance(p.boxes[l], q).distance < c.d_close_o) return false;
    for (int l = 0; l < p.n_walls; ++l)
      if (wall_distance(p.walls[l], q).distance < c.d_close_o) return false;
  }
  return true;
}

}  // namespace

double angle_from_behind(const Problem& p) {
  const Vec2 e = p.pose.position() - p.center.position;
  if (p.center.velocity.norm() <= 0 || e.norm() <= 0) return 0;
  const Vec2 behind = -velocity_direction(p.center.velocity);
  return std::atan2(cross(behind, e), behind.dot(e));
}

int follow_side(const CostSettings& c, const Problem& p, int committed) {
  if (p.mode != CostMode::Follow || p.center.velocity.norm() < c.moving_speed) return 0;
  const double place = std::acos(std::clamp(c.p_val, -1.0, 1.0));  // from behind, either way round
  const double psi = angle_from_behind(p);
  if (committed != 0) {
    const double along = committed * psi;
    if (place - along > kSideOffRemaining && along > -kSideGiveUp) return committed;
    return 0;
  }
  if (std::fabs(psi) > kSideOnAngle || place - std::fabs(psi) <= kSideOffRemaining) return 0;
  // The way the robot already leans first (the shorter arc); exactly behind, counterclockwise.
  const int first = psi < 0 ? -1 : 1;
  for (const int side : {first, -first})
    if (arc_is_free(c, p, psi, side * place)) return side;
  return 0;
}

}  // namespace cohort::nmpfc
