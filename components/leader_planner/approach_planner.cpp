#include "components/leader_planner/approach_planner.h"

#include <algorithm>
#include <cmath>

#include "components/leader_planner/search_planner.h"

namespace cohort::planner {
namespace {

// The rest of the path, judged from the robot's projection on its nearest segment (a robot
// cutting a corner inside the clearance must not make a free path look blocked).
bool ahead_free(const Polyline& path, const ObstacleMap& map, P2 robot) {
  double d;
  const std::size_t k = nearest_segment(path, robot, d);
  if (k + 1 >= path.size()) return map.point_free(path.back());
  const P2 a = path[k], b = path[k + 1];
  const double l2 = dot(b - a, b - a);
  const double t = l2 > 0 ? std::fmin(1.0, std::fmax(0.0, dot(robot - a, b - a) / l2)) : 0.0;
  const P2 here = a + t * (b - a);
  if (map.point_free(here) && !map.segment_free(here, b)) return false;
  for (std::size_t i = k + 1; i + 1 < path.size(); ++i)
    if (!map.segment_free(path[i], path[i + 1])) return false;
  return true;
}

}  // namespace

bool line_clear(const ObstacleMap& map, P2 robot, P2 target, double d_val) {
  const double d = dist(robot, target);
  if (d <= d_val) return true;
  const P2 place = target + (d_val / d) * (robot - target);
  return map.segment_free(robot, place);
}

P2 carrot(const Polyline& path, P2 robot, double lookahead) {
  if (path.empty()) return robot;
  if (path.size() == 1) return path[0];
  double d;
  const std::size_t k = nearest_segment(path, robot, d);
  const P2 a = path[k], b = path[k + 1];
  const double l2 = dot(b - a, b - a);
  const double t = l2 > 0 ? std::fmin(1.0, std::fmax(0.0, dot(robot - a, b - a) / l2)) : 0.0;
  P2 at = a + t * (b - a);
  double left = lookahead;
  for (std::size_t i = k + 1; i < path.size(); ++i) {
    const double l = dist(at, path[i]);
    if (l >= left) return at + (left / l) * (path[i] - at);
    left -= l;
    at = path[i];
  }
  return path.back();
}

ApproachStep approach_step(ApproachState& s, const ApproachConfig& c, const ObstacleMap& map,
                           const Rect& bounds, P2 robot, P2 target, double now, std::uint64_t seed) {
  ApproachStep out;
  // A footprint touching an obstacle is judged, and planned, from the nearest free point.
  P2 from = robot;
  const bool inside = !map.point_free(robot);
  if (inside && !map.nearest_free(robot, 0.05, c.escape_radius, from)) from = robot;
  if (line_clear(map, from, target, c.d_val)) {
    if (!s.path.empty()) {
      s.path.clear();
      ++s.revision;
    }
    return out;
  }

  bool need = s.path.empty() || dist(target, s.target) > c.replan_shift;
  if (!need) {
    double off;
    nearest_segment(s.path, robot, off);
    need = off > c.deviation || !ahead_free(s.path, map, robot);
  }
  if (need && now >= s.retry_at) {
    P2 goal = target;
    bool ok = map.point_free(goal) || map.nearest_free(target, 0.1, c.escape_radius, goal);
    PlanResult r;
    if (ok) {
      PlanRequest req;
      req.start = from;
      req.goal = goal;
      req.bounds = bounds;
      req.seed = plan_seed(seed, s.plans++);
      req.max_iterations = c.max_iterations;
      req.range = c.range;
      r = plan_path(map, req);
      ok = r.ok();
    }
    ++s.revision;
    out.replanned = true;
    if (!ok) {
      s.path.clear();
      s.retry_at = now + c.retry_after;
      out.failed = true;
      return out;
    }
    out.ompl = r.status == PlanStatus::Planned;
    s.path.clear();
    if (inside) s.path.push_back(robot);
    for (const P2& q : r.path) s.path.push_back(q);
    s.goal = goal;
    s.target = target;
    s.retry_at = 0;
  }
  if (s.path.empty()) {
    out.failed = true;
    return out;
  }
  out.detour = true;
  out.waypoint = carrot(s.path, robot, c.lookahead);
  return out;
}

}  // namespace cohort::planner
