#include "components/leader_planner/search_planner.h"

#include <cmath>
#include <limits>

namespace cohort::planner {
namespace {

// Passes alternate the lane direction (see search_pattern.h).
LawnmowerSpec spec_of(const SearchConfig& c, const Rect& area, std::uint32_t sweep) {
  return {area, c.spacing, c.margin, sweep % 2 == 0};
}

Rect grown(const Rect& r, double m) {
  return {{r.min.x - m, r.min.y - m}, {r.max.x + m, r.max.y + m}};
}

// Starts a new pass over the area from where the robot is.
void new_pattern(SearchState& s, const SearchConfig& c, const Rect& area, P2 robot) {
  s.area = area;
  s.pattern = lawnmower(spec_of(c, area, s.sweep), robot);
  s.next = 0;
}

// Moves on to the next pattern point; a finished pattern starts the next pass from the robot.
void advance(SearchState& s, const SearchConfig& c, P2 robot) {
  if (++s.next >= s.pattern.size()) {
    ++s.sweep;
    new_pattern(s, c, s.area, robot);
  }
}

// Skips the pattern points already within reach.
bool advance_reached(SearchState& s, const SearchConfig& c, P2 robot) {
  bool moved = false;
  for (std::size_t guard = 0; guard <= 2 * s.pattern.size() + 2; ++guard) {
    if (s.pattern.empty() || dist(robot, s.pattern[s.next]) > c.reach_tolerance) break;
    moved = true;
    advance(s, c, robot);
  }
  return moved;
}

// The part of the path still ahead of the robot is collision-free.
bool path_ahead_free(const SearchState& s, const ObstacleMap& map, P2 robot) {
  double d;
  const std::size_t k = nearest_segment(s.path, robot, d);
  if (k + 1 >= s.path.size()) return map.point_free(s.path.back());
  // Judge the rest of the current segment from the robot's projection on it, not from the robot:
  // a robot cutting a corner inside the clearance must not make a free path look blocked.
  const P2 a = s.path[k], b = s.path[k + 1];
  const double l2 = dot(b - a, b - a);
  const double t = l2 > 0 ? std::fmin(1.0, std::fmax(0.0, dot(robot - a, b - a) / l2)) : 0.0;
  const P2 here = a + t * (b - a);
  // A segment leaving an obstacle (the way out after being pushed in) is never free: skip it.
  if (map.point_free(here) && !map.segment_free(here, b)) return false;
  for (std::size_t i = k + 1; i + 1 < s.path.size(); ++i)
    if (!map.segment_free(s.path[i], s.path[i + 1])) return false;
  return true;
}

void append(Polyline& path, const Polyline& leg, std::size_t max_points) {
  for (const P2& p : leg) {
    if (!path.empty() && dist(path.back(), p) < 1e-9) continue;
    if (path.size() >= max_points) return;
    path.push_back(p);
  }
}

// No path for now: drop the old one (so the follower stops rather than drive into what blocks
// it) and wait before trying again, so an unreachable pattern cannot eat every step.
SearchStep& fail(SearchState& s, const SearchConfig& c, double now, SearchStep& out) {
  out.failed = true;
  if (!s.path.empty()) {
    s.path.clear();
    ++s.revision;
    out.replanned = true;
  }
  s.retry_at = now + c.retry_after;
  return out;
}

// Starts a pattern when there is none (`fresh`) or the area changed, moves past the points within
// reach, and says whether this step plans a new path; out.reason says why.
bool wants_path(SearchState& s, const SearchConfig& c, const ObstacleMap& map, const Rect& area, P2 robot,
                double now, bool fresh, SearchStep& out) {
  if (fresh) {
    new_pattern(s, c, area, robot);
    out.reason = "new search";
  } else if (area != s.area) {
    new_pattern(s, c, area, robot);
    out.reason = "area changed";
  }
  if (s.pattern.empty()) return false;  // nothing to search (empty area)
  if (advance_reached(s, c, robot) && !out.reason) out.reason = "waypoint reached";
  if (out.reason) return true;
  if (now < s.retry_at) return false;  // the last attempt failed: wait a little
  double off;
  nearest_segment(s.path, robot, off);
  if (s.path.empty())
    out.reason = "no path";
  else if (off > c.deviation)
    out.reason = "off path";
  else if (!path_ahead_free(s, map, robot))
    out.reason = "path blocked";
  return out.reason != nullptr;
}

// Where a robot at `robot` moving at `velocity` [m/s] can stop braking at c.brake_accel, or as far
// along that line as is free; the robot itself when that is within 5 cm.
P2 run_on(const SearchConfig& c, const ObstacleMap& map, P2 robot, P2 velocity) {
  const double v = norm(velocity);
  const P2 stop = robot + (v / (2 * c.brake_accel)) * velocity;
  if (dist(stop, robot) <= 0.05) return robot;
  double lo = 0;
  if (map.segment_free(robot, stop)) {
    lo = 1;
  } else {
    double hi = 1;
    for (int i = 0; i < 16; ++i) {
      const double mid = 0.5 * (lo + hi);
      (map.segment_free(robot, robot + mid * (stop - robot)) ? lo : hi) = mid;
    }
  }
  return robot + lo * (stop - robot);
}

// The start of a new path (`path` holds the robot): a footprint touching an obstacle first steps
// out to the nearest free point; a new search (`fresh`) first runs on to where the robot stops.
// Returns false when no free point is near.
bool path_start(const SearchConfig& c, const ObstacleMap& map, P2 robot, P2 velocity, bool fresh,
                Polyline& path, P2& from) {
  if (!map.point_free(robot)) {
    P2 free;
    if (!map.nearest_free(robot, 0.05, c.escape_radius, free)) return false;
    path.push_back(free);
    from = free;
  } else if (fresh && c.brake_accel > 0) {
    const P2 q = run_on(c, map, robot, velocity);
    if (dist(q, robot) > 0.05) {
      path.push_back(q);
      from = q;
    }
  }
  return true;
}

// Plans legs from `from` through the next pattern points (up to c.horizon legs in c.max_attempts
// tries) and appends them to `path`; an unreachable first point is given up. Returns the legs
// planned.
int plan_legs(SearchState& s, const SearchConfig& c, const ObstacleMap& map, std::uint64_t seed, P2 robot,
              P2 from, Polyline& path, SearchStep& out) {
  // The area's edge is a boundary (the field's walls): the footprint stays inside it.
  const Rect bounds = grown(s.area, c.bounds_margin - map.footprint());
  int legs = 0, attempts = 0;
  std::size_t idx = s.next;
  while (legs < c.horizon && attempts < c.max_attempts) {
    ++attempts;
    PlanRequest req;
    req.start = from;
    req.goal = s.pattern[idx];
    req.bounds = bounds;
    req.seed = plan_seed(seed, s.plans++);
    req.max_iterations = c.max_iterations;
    req.range = c.range;
    PlanResult r = plan_path(map, req);
    if (r.status == PlanStatus::InvalidGoal) {
      // The pattern point lies in an obstacle: search from the nearest free point instead.
      P2 moved;
      if (map.nearest_free(req.goal, 0.1, c.escape_radius, moved)) {
        s.pattern[idx] = moved;
        req.goal = moved;
        req.seed = plan_seed(seed, s.plans++);
        r = plan_path(map, req);
      }
    }
    if (r.status == PlanStatus::Planned) ++out.ompl_plans;
    if (!r.ok()) {
      if (legs > 0) break;  // keep the legs found so far
      // The first leg is unreachable for now: give the point up and head for the next one.
      ++out.skipped;
      advance(s, c, robot);
      idx = s.next;
      continue;
    }
    append(path, r.path, c.max_points);
    from = r.path.back();
    ++legs;
    if (++idx >= s.pattern.size()) break;  // the path ends with the pattern
  }
  return legs;
}

}  // namespace

std::size_t nearest_segment(const Polyline& path, P2 p, double& distance) {
  distance = std::numeric_limits<double>::infinity();
  if (path.empty()) return 0;
  if (path.size() == 1) {
    distance = dist(path[0], p);
    return 0;
  }
  std::size_t best = 0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double d = segment_distance(p, path[i], path[i + 1]);
    if (d < distance) {
      distance = d;
      best = i;
    }
  }
  return best;
}

void reset_search(SearchState& s) {
  s.pattern.clear();
  s.path.clear();
  s.next = 0;
}

SearchStep search_step(SearchState& s, const SearchConfig& c, const ObstacleMap& map, const Rect& area,
                       P2 robot, double now, std::uint64_t seed, P2 velocity) {
  SearchStep out;
  const bool fresh = s.pattern.empty();
  if (!wants_path(s, c, map, area, robot, now, fresh, out)) return out;
  Polyline path{robot};
  P2 from = robot;
  if (!path_start(c, map, robot, velocity, fresh, path, from)) return fail(s, c, now, out);
  const int legs = plan_legs(s, c, map, seed, robot, from, path, out);
  s.ompl_plans += static_cast<std::uint64_t>(out.ompl_plans);
  if (legs == 0) return fail(s, c, now, out);
  s.path = std::move(path);
  s.retry_at = 0;
  ++s.revision;
  out.replanned = true;
  return out;
}

}  // namespace cohort::planner
