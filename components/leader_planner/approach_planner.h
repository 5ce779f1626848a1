// A robot's way to the target in Track mode when the straight line to it is blocked (the ball
// rolled through a gap in a barrier the robot cannot pass). The NMPFC is a local
// optimiser with a 0.7 s horizon: pulled straight at the target and pushed off the obstacles, it
// can settle in front of a gap for good. This finds a collision-free path round (OMPL, the same
// planner and libccd checks as the search: ompl_planner.h) and hands out a carrot on it, until
// the line from the robot to the target's neighbourhood is clear again.
//
// "Clear": the footprint swept from the robot to the point D_val short of the target (where the
// formation wants the robot) touches nothing. The path is kept between steps and replanned only
// when needed (none yet, the target moved, the robot strayed from it, or it became blocked), so
// the carrot does not jump from one random plan to the next. Plain copyable data, deterministic
// for the same seed and inputs.
#pragma once

#include <cstdint>

#include "components/leader_planner/obstacle_map.h"
#include "components/leader_planner/ompl_planner.h"

namespace cohort::planner {

/// How a detour is judged and planned.
struct ApproachConfig {
  double d_val = 1.2;         ///< distance the formation keeps to the target [m]
  double lookahead = 1.0;     ///< carrot distance along the path [m]
  double replan_shift = 0.5;  ///< the target moved this far from the path's goal: replan [m]
  double deviation = 2.0;  ///< the robot this far from the path: replan [m] (README: far, so the side round
                           ///< an obstacle holds)
  double escape_radius = 2.0;  ///< how far to look for a free point near a blocked one [m]
  int max_iterations = 5000;   ///< RRT-Connect iterations per plan
  double range = 0.0;          ///< RRT-Connect edge length [m] (0: OMPL's default)
  double retry_after = 0.5;    ///< wait after a failed plan [s]
};

/// What a robot keeps between steps: its current detour.
struct ApproachState {
  Polyline path;               ///< current detour, empty when none
  P2 goal;                     ///< where it ends [m]
  P2 target;                   ///< the target it was planned for [m]
  std::uint32_t revision = 0;  ///< increments with every new path
  std::uint64_t plans = 0;     ///< plans made: numbers the plan seeds
  double retry_at = 0;         ///< no plan before this time after a failure [s]
};

/// The outcome of one step.
struct ApproachStep {
  bool detour = false;     ///< the line is blocked and a path round is known: head for waypoint
  P2 waypoint;             ///< [m]
  bool replanned = false;  ///< planned this step
  bool ompl = false;       ///< that plan needed OMPL
  bool failed = false;     ///< blocked, but no path found (no detour: the NMPFC does what it can)
};

/// The footprint swept from `robot` to the point D_val short of `target` touches nothing (true
/// within D_val of the target). False when the robot's own footprint already touches an
/// obstacle: approach_step then plans from the nearest free point.
bool line_clear(const ObstacleMap& map, P2 robot, P2 target, double d_val);

/// The point `lookahead` [m] along the path ahead of the robot's projection on its nearest segment
/// (the path's end when it is nearer).
P2 carrot(const Polyline& path, P2 robot, double lookahead);

/// One step for a robot at `robot` going to `target` among the map's obstacles, the sampling
/// region `bounds` (the field inside its walls) at time `now` [s]; plan seeds derive from `seed`.
ApproachStep approach_step(ApproachState& s, const ApproachConfig& c, const ObstacleMap& map,
                           const Rect& bounds, P2 robot, P2 target, double now, std::uint64_t seed);

}  // namespace cohort::planner
