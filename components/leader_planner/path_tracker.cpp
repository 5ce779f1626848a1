#include "components/leader_planner/path_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cohort::planner {
namespace {

const double kPi = std::acos(-1.0);

double clamp(double x, double lo, double hi) {
  return std::min(hi, std::max(lo, x));
}

// Point at arc length s along the path (clamped to its ends).
P2 point_at(const Polyline& p, const std::vector<double>& arc, double s) {
  if (s <= 0) return p.front();
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    if (s <= arc[i + 1]) {
      const double l = arc[i + 1] - arc[i];
      const double t = l > 0 ? (s - arc[i]) / l : 0.0;
      return p[i] + t * (p[i + 1] - p[i]);
    }
  }
  return p.back();
}

}  // namespace

double wrap_angle(double a) {
  a = std::fmod(a + kPi, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a - kPi;
}

double corner_speed(const TrackerConfig& c, double phi) {
  phi = std::fabs(phi);
  if (phi < 1e-6) return std::numeric_limits<double>::infinity();
  const double t = std::tan(std::min(phi, kPi - 1e-6) / 2);
  const double radius = c.lookahead / t;
  return std::max(c.min_corner_speed, std::sqrt(c.lateral_accel * radius));
}

TrackerCommand track(TrackerState& s, const TrackerConfig& c, const Polyline& path, std::uint32_t revision,
                     const TrackerRobot& robot, double dt) {
  if (!s.active) {
    s.active = true;
    s.velocity = robot.velocity;
    s.w = robot.w;
    s.heading = robot.theta;
    s.segment = 0;
    s.revision = revision;
    s.taking_over = true;
  }
  if (revision != s.revision) {
    s.revision = revision;
    s.segment = 0;
  }

  TrackerCommand out;
  P2 want{0, 0};
  if (path.size() >= 2) {
    std::vector<double> arc(path.size(), 0.0);
    for (std::size_t i = 1; i < path.size(); ++i) arc[i] = arc[i - 1] + dist(path[i - 1], path[i]);
    const double total = arc.back();

    // Progress: nearest segment among the last one and those just ahead, so the robot neither
    // runs back nor jumps ahead where a path passes near itself.
    s.segment = std::min(s.segment, path.size() - 2);
    std::size_t best = s.segment;
    double best_d = std::numeric_limits<double>::infinity();
    const double window = arc[s.segment + 1] + 2 * c.lookahead + c.speed * dt;
    for (std::size_t i = s.segment; i + 1 < path.size() && arc[i] <= window; ++i) {
      const double d = segment_distance(robot.position, path[i], path[i + 1]);
      if (d < best_d - 1e-12) {
        best_d = d;
        best = i;
      }
    }
    s.segment = best;
    const P2 a = path[best], b = path[best + 1];
    const double l = arc[best + 1] - arc[best];
    const double t = l > 0 ? clamp(dot(robot.position - a, b - a) / (l * l), 0.0, 1.0) : 0.0;
    const double here = arc[best] + t * l;

    // Speed profile: cruise, every corner ahead, and the end.
    const double to_end = total - here;
    double limit = std::min(c.speed, std::sqrt(2 * c.accel * std::max(0.0, to_end)));
    for (std::size_t k = best + 1; k + 1 < path.size(); ++k) {
      if (arc[k] + c.lookahead < here) continue;
      const P2 in = path[k] - path[k - 1], outd = path[k + 1] - path[k];
      if (norm(in) < 1e-9 || norm(outd) < 1e-9) continue;
      const double phi = std::atan2(cross(in, outd), dot(in, outd));
      const double vc = corner_speed(c, phi);
      const double d = std::max(0.0, arc[k] - c.lookahead - here);
      limit = std::min(limit, std::sqrt(vc * vc + 2 * c.accel * d));
      if (arc[k] - here > c.speed * c.speed / (2 * c.accel) + c.lookahead) break;  // beyond braking reach
    }
    out.speed_limit = limit;

    const P2 end = path.back();
    if (to_end < c.goal_tolerance && dist(robot.position, end) < c.goal_tolerance) {
      out.done = true;
    } else {
      const P2 carrot = point_at(path, arc, here + c.lookahead);
      const P2 to = carrot - robot.position;
      const double n = norm(to);
      if (n > 1e-9) want = (limit / n) * to;
    }
  } else {
    out.done = true;
  }

  // Bounded change of the velocity vector; harder while taking over from above the profile.
  const P2 dv = want - s.velocity;
  if (norm(s.velocity) <= out.speed_limit + 1e-9) s.taking_over = false;
  const double dvn = norm(dv), dmax = (s.taking_over ? std::max(c.accel, c.brake) : c.accel) * dt;
  s.velocity = dvn > dmax ? s.velocity + (dmax / dvn) * dv : want;

  // Face the direction of motion.
  const double speed = norm(s.velocity);
  if (speed > c.face_speed) s.heading = std::atan2(s.velocity.y, s.velocity.x);
  const double w_want =
      clamp(c.heading_gain * wrap_angle(s.heading - robot.theta), -c.turn_rate, c.turn_rate);
  s.w += clamp(w_want - s.w, -c.turn_accel * dt, c.turn_accel * dt);

  const double ct = std::cos(robot.theta), st = std::sin(robot.theta);
  out.velocity = s.velocity;
  out.v = ct * s.velocity.x + st * s.velocity.y;
  out.vn = -st * s.velocity.x + ct * s.velocity.y;
  out.w = s.w;
  return out;
}

}  // namespace cohort::planner
