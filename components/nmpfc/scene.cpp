#include "components/nmpfc/scene.h"

#include <algorithm>
#include <cmath>

#include "components/nmpfc/covariance.h"
#include "components/nmpfc/limits.h"

namespace cohort::nmpfc {

namespace {
// Margin added to the reach of the robot when culling, for rounding and finite differences [m].
constexpr double kCullMargin = 0.05;
}  // namespace

double ideal_merged_determinant(int n, double d, double k1, double k2) {
  const double a = 1.0 / (k1 * d * d), b = 1.0 / (k2 * d);
  if (n <= 1) return 1.0 / (a * b);
  const double e = 0.5 * n * (a + b);
  return 1.0 / (e * e);
}

namespace {

// Target (eq. 6-7) or leader (constant velocity) over the horizon, and the line of sight at k.
void predict_center(const Config& c, const Problem& p, Scene& s) {
  const CostSettings& cs = c.cost;
  TargetState t = p.center;
  const double friction = p.mode == CostMode::Track ? cs.b_fc : 1.0;
  for (int i = 0; i <= cs.np; ++i) {
    if (i > 0) t = step_target(t, friction, cs.T);
    s.center[i] = t.position;
    s.center_vel[i] = t.velocity;
    const double speed = t.velocity.norm();
    s.center_dir[i] = velocity_direction(t.velocity);
    const double span = cs.moving_speed - cs.still_speed;
    s.moving[i] = span > 0 ? std::clamp((speed - cs.still_speed) / span, 0.0, 1.0)
                           : (speed > cs.still_speed ? 1.0 : 0.0);
    s.rest_vel[i] = s.moving[i] * t.velocity;
  }
  const Vec2 r0 = s.center[0] - p.pose.position();
  s.center_distance = r0.norm();
  s.radial = s.center_distance > 1e-9 ? Vec2(r0 / s.center_distance) : Vec2(s.cos0, s.sin0);
  s.tangential = rot90(s.radial);
}

// Whether culling may drop what cannot come near (one-sided terms are zero beyond their reach).
bool culls(const Config& c) {
  return c.cull && c.cost.proximity == Proximity::OneSided;
}

// Mates at constant velocity, culled by what the robot can reach.
void keep_mates(const Config& c, const Problem& p, Scene& s) {
  const CostSettings& cs = c.cost;
  const double T = cs.T;
  const double reach_m = std::max(cs.d_m, cs.d_close);
  const Vec2 p0 = p.pose.position();
  s.n_mates = 0;
  for (int j = 0; j < p.n_mates && j < kMaxMates; ++j) {
    const Mate& m = p.mates[j];
    bool keep = !culls(c);
    for (int i = cs.n1; i <= cs.np && !keep; ++i) {
      const Vec2 mi = m.position + (T * i) * m.velocity;
      keep = (mi - p0).norm() - (c.limits.v_max * T * i + kCullMargin) < reach_m;
    }
    if (!keep) continue;
    for (int i = 0; i <= cs.np; ++i) s.mate[i][s.n_mates] = m.position + (T * i) * m.velocity;
    ++s.n_mates;
  }
}

// Discs, boxes and walls, culled by what the robot can reach.
void keep_obstacles(const Config& c, const Problem& p, Scene& s) {
  const CostSettings& cs = c.cost;
  const double reach_o = std::max(cs.d_o, cs.d_close_o);
  const double reach_edge = c.limits.v_max * cs.T * cs.np + kCullMargin;
  const Vec2 p0 = p.pose.position();
  s.n_obstacles = 0;
  for (int l = 0; l < p.n_obstacles && l < kMaxObstacles; ++l) {
    const DiscObstacle& o = p.obstacles[l];
    const double edge = (vec(o.center) - p0).norm() - o.radius;
    const bool keep = !culls(c) || edge - reach_edge < reach_o;
    if (keep) s.obstacle[s.n_obstacles++] = o;
  }
  s.n_boxes = 0;
  for (int l = 0; l < p.n_boxes && l < kMaxObstacles; ++l) {
    const bool keep = !culls(c) || box_distance(p.boxes[l], p0).distance - reach_edge < reach_o;
    if (keep) s.box[s.n_boxes++] = p.boxes[l];
  }
  s.n_walls = 0;
  for (int l = 0; l < p.n_walls && l < 4; ++l) {
    const bool keep =
        !culls(c) || wall_distance(p.walls[l], p0).distance - reach_edge < std::max(cs.d_wall, cs.d_close_o);
    if (keep) s.wall[s.n_walls++] = p.walls[l];
  }
}

// (18a): the mates' part of the merged information, which the robot's controls do not change.
void mates_information(const Config& c, const Problem& p, Scene& s) {
  const CostSettings& cs = c.cost;
  s.covariance = p.mode == CostMode::Track && cs.w.a > 0;
  if (!s.covariance) return;
  // Covariance intersection never beats the best single estimate: normalise by a lone robot.
  const int team = cs.merge == Merge::Information ? 1 + p.n_mates : 1;
  s.cov_scale = 1.0 / ideal_merged_determinant(team, std::max(cs.d_val, cs.cov_min_distance), cs.k1, cs.k2);
  for (int i = 0; i <= cs.np; ++i) {
    Mat2 info = Mat2::Zero();
    bool first = true;
    for (int j = 0; j < p.n_mates && j < kMaxMates; ++j) {
      const Mate& m = p.mates[j];
      const Vec2 mi = m.position + (cs.T * i) * m.velocity;
      Vec2 rj = s.center[i] - mi;
      const double dj = rj.norm();
      if (cs.uncertainty == Uncertainty::Bearings && dj > 1e-12) rj *= cs.d_val / dj;
      const Mat2 mj = world_information(rj, cs.k1, cs.k2, uncertainty_min_distance(cs));
      if (cs.merge == Merge::Information || first) {
        info += mj;
      } else {
        const double w = intersection_weight(info, mj);
        info = w * info + (1.0 - w) * mj;
      }
      first = false;
    }
    s.mates_info[i] = info;
  }
}

// The spread term: the mates' unit bearings from the target, summed.
void mates_bearings(const Config& c, const Problem& p, Scene& s) {
  const CostSettings& cs = c.cost;
  s.spread = p.mode == CostMode::Track && cs.w.spread > 0 && p.n_mates > 0;
  if (!s.spread) return;
  const int team = 1 + std::min(p.n_mates, kMaxMates);
  s.spread_scale = 1.0 / (team * team);
  for (int i = 0; i <= cs.np; ++i) {
    Vec2 sum = Vec2::Zero();
    for (int j = 0; j < p.n_mates && j < kMaxMates; ++j) {
      const Vec2 e = p.mates[j].position + (cs.T * i) * p.mates[j].velocity - s.center[i];
      const double n = e.norm();
      if (n > 1e-12) sum += e / n;
    }
    s.mates_bearings[i] = sum;
  }
}

}  // namespace

void prepare(const Config& c, const Problem& p, Scene& s) {
  s.mode = p.mode;
  s.start = p.pose;
  s.cos0 = std::cos(p.pose.theta);
  s.sin0 = std::sin(p.pose.theta);
  s.previous = clamp_speed(p.previous, c.limits);  // keeps the projection idempotent
  s.side = p.mode == CostMode::Follow ? p.side : 0;
  predict_center(c, p, s);
  keep_mates(c, p, s);
  keep_obstacles(c, p, s);
  mates_information(c, p, s);
  mates_bearings(c, p, s);
}

}  // namespace cohort::nmpfc
