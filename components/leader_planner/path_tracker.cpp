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

// Starts tracking from the robot's measured motion, or restarts progress on a new revision.
void begin(TrackerState& s, std::uint32_t revision, const TrackerRobot& robot) {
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
}

// Where the robot is along the path.
struct Progress {
  std::size_t segment = 0;  ///< segment it is projected on
  double here = 0;          ///< arc length of its projection [m]
};

// Progress: the nearest segment among the last one and those just ahead, so the robot neither
// runs back nor jumps ahead where a path passes near itself.
Progress progress(TrackerState& s, const TrackerConfig& c, const Polyline& path,
                  const std::vector<double>& arc, P2 position, double dt) {
  s.segment = std::min(s.segment, path.size() - 2);
  std::size_t best = s.segment;
  double best_d = std::numeric_limits<double>::infinity();
  const double window = arc[s.segment + 1] + 2 * c.lookahead + c.speed * dt;
  for (std::size_t i = s.segment; i + 1 < path.size() && arc[i] <= window; ++i) {
    const double d = segment_distance(position, path[i], path[i + 1]);
    if (d < best_d - 1e-12) {
      best_d = d;
      best = i;
    }
  }
  s.segment = best;
  const P2 a = path[best], b = path[best + 1];
  const double l = arc[best + 1] - arc[best];
  const double t = l > 0 ? clamp(dot(position - a, b - a) / (l * l), 0.0, 1.0) : 0.0;
  return {best, arc[best] + t * l};
}

// Speed profile at the robot's progress [m/s]: cruise, every corner ahead, and the end.
double speed_limit(const TrackerConfig& c, const Polyline& path, const std::vector<double>& arc,
                   const Progress& at) {
  const double here = at.here;
  const double to_end = arc.back() - here;
  double limit = std::min(c.speed, std::sqrt(2 * c.accel * std::max(0.0, to_end)));
  for (std::size_t k = at.segment + 1; k + 1 < path.size(); ++k) {
    if (arc[k] + c.lookahead < here) continue;
    const P2 in = path[k] - path[k - 1], outd = path[k + 1] - path[k];
    if (norm(in) < 1e-9 || norm(outd) < 1e-9) continue;
    const double phi = std::atan2(cross(in, outd), dot(in, outd));
    const double vc = corner_speed(c, phi);
    const double d = std::max(0.0, arc[k] - c.lookahead - here);
    limit = std::min(limit, std::sqrt(vc * vc + 2 * c.accel * d));
    if (arc[k] - here > c.speed * c.speed / (2 * c.accel) + c.lookahead) break;  // beyond braking reach
  }
  return limit;
}

// The world velocity wanted along the path, toward the carrot at the profile's speed (zero at the
// path's end or without a path); sets out.speed_limit and out.done.
P2 wanted_velocity(TrackerState& s, const TrackerConfig& c, const Polyline& path, const TrackerRobot& robot,
                   double dt, TrackerCommand& out) {
  if (path.size() < 2) {
    out.done = true;
    return {0, 0};
  }
  std::vector<double> arc(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) arc[i] = arc[i - 1] + dist(path[i - 1], path[i]);
  const Progress at = progress(s, c, path, arc, robot.position, dt);
  out.speed_limit = speed_limit(c, path, arc, at);
  if (arc.back() - at.here < c.goal_tolerance && dist(robot.position, path.back()) < c.goal_tolerance) {
    out.done = true;
    return {0, 0};
  }
  const P2 carrot = point_at(path, arc, at.here + c.lookahead);
  const P2 to = carrot - robot.position;
  const double n = norm(to);
  return n > 1e-9 ? (out.speed_limit / n) * to : P2{0, 0};
}

// Bounded change of the velocity vector toward `want`, harder while taking over from above the
// profile; then the yaw rate that faces the direction of motion.
void steer(TrackerState& s, const TrackerConfig& c, P2 want, double limit, const TrackerRobot& robot,
           double dt) {
  const P2 dv = want - s.velocity;
  if (norm(s.velocity) <= limit + 1e-9) s.taking_over = false;
  const double dvn = norm(dv), dmax = (s.taking_over ? std::max(c.accel, c.brake) : c.accel) * dt;
  s.velocity = dvn > dmax ? s.velocity + (dmax / dvn) * dv : want;

  const double speed = norm(s.velocity);
  if (speed > c.face_speed) s.heading = std::atan2(s.velocity.y, s.velocity.x);
  const double w_want =
      clamp(c.heading_gain * wrap_angle(s.heading - robot.theta), -c.turn_rate, c.turn_rate);
  s.w += clamp(w_want - s.w, -c.turn_accel * dt, c.turn_accel * dt);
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
  begin(s, revision, robot);
  TrackerCommand out;
  const P2 want = wanted_velocity(s, c, path, robot, dt, out);
  steer(s, c, want, out.speed_limit, robot, dt);
  const double ct = std::cos(robot.theta), st = std::sin(robot.theta);
  out.velocity = s.velocity;
  out.v = ct * s.velocity.x + st * s.velocity.y;
  out.vn = -st * s.velocity.x + ct * s.velocity.y;
  out.w = s.w;
  return out;
}

}  // namespace cohort::planner
