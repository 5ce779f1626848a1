// The searching leader's planner: walks a search pattern and keeps a collision-free path through
// its next few points, replanning when a point is reached, when the path is blocked, when the
// robot strays from it, or when the area changes.
//
// All of it lives in SearchState (plain, copyable data), so a component can keep it in its
// Context, and a step is a function of that state and its inputs: with the same seed and inputs
// it plans the same paths (see ompl_planner.h for how OMPL is kept deterministic).
#pragma once

#include <cstdint>

#include "components/leader_planner/obstacle_map.h"
#include "components/leader_planner/ompl_planner.h"
#include "components/leader_planner/search_pattern.h"

namespace cohort::planner {

struct SearchConfig {
  double spacing = 3.0;          ///< largest lane spacing of the lawnmower [m]
  P2 margin{1.2, 1.2};           ///< lane inset from the area's edges, x and y [m]
  double reach_tolerance = 0.4;  ///< a pattern point is reached within this distance [m]
  int horizon = 2;               ///< pattern legs ahead that each path covers
  double deviation = 1.0;        ///< distance from the path that forces a replan [m]
  double bounds_margin = 0.0;    ///< how far beyond the area the footprint may go around obstacles [m]
  double escape_radius = 2.0;    ///< how far to look for a free point near a blocked one [m]
  int max_iterations = 20000;    ///< RRT-Connect iterations per leg
  double range = 0.0;            ///< RRT-Connect edge length [m] (0: OMPL's default)
  std::size_t max_points = 64;   ///< most vertices in a path
  int max_attempts = 4;          ///< legs planned at most in one step before giving up for now
  double retry_after = 0.5;      ///< wait after a step found no path at all [s]
  /// Braking of the path follower [m/s^2]: a new search starts with the straight stretch the
  /// robot needs to stop from the velocity it has when it takes the lead (0: start at the robot).
  double brake_accel = 0.0;
};

/// Everything the planner remembers between steps.
struct SearchState {
  Rect area;                     ///< area the pattern was made for
  Polyline pattern;              ///< the search pattern, empty before the first step
  std::size_t next = 0;          ///< pattern point headed for
  std::uint32_t sweep = 0;       ///< whole passes over the area completed
  Polyline path;                 ///< the current path, empty when none
  std::uint32_t revision = 0;    ///< increments with every new path
  std::uint64_t plans = 0;       ///< legs planned so far: numbers the plan seeds
  std::uint64_t ompl_plans = 0;  ///< legs that needed OMPL
  double retry_at = 0;           ///< no replanning before this time after a failure [s]
};

/// What one step did.
struct SearchStep {
  bool replanned = false;        ///< a new path is in the state
  const char* reason = nullptr;  ///< why it replanned (a string literal), or nullptr
  int ompl_plans = 0;            ///< OMPL calls made in this step
  int skipped = 0;               ///< pattern points given up as unreachable
  bool failed = false;           ///< wanted a path but found none this step
};

/// Forgets the pattern and path, so the next step starts a fresh pattern from the robot
/// (a new search); keeps the plan counter so seeds never repeat.
void reset_search(SearchState& s);

/// One planner step at time `now` [s] for a robot at `robot` searching `area` among the map's
/// obstacles; `seed` is the stream all plan seeds derive from. A path that cannot be replanned is
/// dropped (an empty path tells the follower to stop). `velocity` [m/s] is the robot's: a new
/// search with c.brake_accel > 0 first runs on straight to where the robot can stop (the part of
/// that stretch free of obstacles and walls), so a robot taking the lead at speed is not swept
/// past its first corner into a wall.
SearchStep search_step(SearchState& s, const SearchConfig& c, const ObstacleMap& map, const Rect& area,
                       P2 robot, double now, std::uint64_t seed, P2 velocity = {});

/// Index of the path segment nearest to p and the distance to it [m] (segment i joins vertex i
/// and i+1; a one-point path has segment 0).
std::size_t nearest_segment(const Polyline& path, P2 p, double& distance);

}  // namespace cohort::planner
