// One collision-free path between two points, planned with OMPL's RRT-Connect in the plane.
//
// The robot is omnidirectional and its footprint a disc, so heading does not change what it
// collides with: planning happens in R^2 (a RealVectorStateSpace), with states checked by
// ObstacleMap::point_free and motions by ObstacleMap::segment_free (exact swept-disc checks, so
// there is no motion-resolution parameter to tune).
//
// Determinism. OMPL's global seed (ompl::RNG::setSeed) is process-wide, may be set only before the
// first RNG exists, and every RNG created afterwards draws its seed from a shared generator, so a
// plan would depend on how many RNGs the process made before it (other tests, other instances).
// Instead each call builds its own OMPL problem and gives it one random source of its own:
//   - the state sampler is a RealVectorStateSampler whose RNG gets setLocalSeed(request.seed);
//     it is RRT-Connect's only consumer of randomness for a single goal state;
//   - both trees use NearestNeighborsLinear (GNAT, OMPL's default, picks pivots with an RNG of
//     its own seeded from the shared generator; its answers are exact, but ties could differ);
//   - the planner stops after a number of iterations, never after a wall-clock time;
//   - the result is smoothed by tighten() and shortcut(), which use no randomness (OMPL's
//     PathSimplifier draws from an RNG of its own).
// The same request therefore gives the same path in any process, whatever ran before.
// OMPL's console output is switched off once (components do no I/O): that setting is global.
#pragma once

#include <cstdint>

#include "components/leader_planner/obstacle_map.h"
#include "components/leader_planner/plane.h"

namespace cohort::planner {

/// What to plan.
struct PlanRequest {
  P2 start;                    ///< [m]
  P2 goal;                     ///< [m]
  Rect bounds;                 ///< sampling region; grown to hold start and goal [m]
  std::uint32_t seed = 1;      ///< seed of this plan's random stream (0 is taken as 1)
  int max_iterations = 20000;  ///< RRT-Connect iterations before giving up
  double range = 0.0;          ///< longest tree edge [m]; 0 picks OMPL's default (20% of extent)
};

enum class PlanStatus {
  Straight,      ///< the straight segment is free: OMPL was not needed
  Planned,       ///< OMPL found a path
  InvalidStart,  ///< the footprint at the start touches an obstacle
  InvalidGoal,   ///< the footprint at the goal touches an obstacle
  Failed,        ///< no path within max_iterations
};

/// Name of a status, for warnings and test output.
const char* to_string(PlanStatus s);

struct PlanResult {
  PlanStatus status = PlanStatus::Failed;
  Polyline path;       ///< start ... goal, smoothed; empty unless Straight or Planned
  int iterations = 0;  ///< RRT-Connect iterations used (0 for Straight)
  bool ok() const { return status == PlanStatus::Straight || status == PlanStatus::Planned; }
};

/// Plans from request.start to request.goal around the map's obstacles.
PlanResult plan_path(const ObstacleMap& map, const PlanRequest& request);

/// Greedy shortcut: from each kept vertex jump to the farthest later vertex in free sight.
/// Deterministic; keeps the first and the last vertex.
Polyline shortcut(const ObstacleMap& map, const Polyline& path);

/// Pulls a free path taut around the obstacles: splits it into pieces of at most `piece` [m],
/// moves every inner vertex toward the midpoint of its neighbours as far as both its segments
/// stay free (`rounds` passes), then shortcuts. An RRT path wanders; this makes it hug the
/// obstacles it passes, which keeps a searching leader near its lane. Deterministic.
Polyline tighten(const ObstacleMap& map, const Polyline& path, double piece = 0.5, int rounds = 12);

/// A 32-bit seed for plan number `k` of a stream seeded with `seed` (splitmix64 mixing, never 0).
std::uint32_t plan_seed(std::uint64_t seed, std::uint64_t k);

}  // namespace cohort::planner
