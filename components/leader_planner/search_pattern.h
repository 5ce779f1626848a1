// Search patterns: the ordered points a searching leader visits to cover a rectangle.
//
// Lawnmower (boustrophedon) is the default: parallel lanes along the longer side of the area,
// joined at alternate ends. The leader does not search alone: its followers hold D_val around it,
// so the team sweeps a band wider than one robot's view, and a lawnmower covers a rectangle with
// that band in the shortest path with the fewest turns. Few turns matter here: the paper (Sim 3)
// shows followers losing formation at each of the leader's re-orientations, and its own leader
// path is two lanes of such a pattern. The time to cover the area is then bounded by
// length / speed (see lawnmower_length), which the target-loss tests use as their search bound.
// Successive passes alternate the lane direction (cross-hatching): a pass then begins with a
// quarter turn where the last one ended instead of reversing along its last lane, and a target
// hidden behind an obstacle on one pass is looked at from another side on the next.
#pragma once

#include "components/leader_planner/plane.h"

namespace cohort::planner {

/// How a lawnmower is laid out.
struct LawnmowerSpec {
  Rect area;                 ///< area to cover [m]
  double spacing = 3.0;      ///< largest distance between neighbouring lanes [m]
  P2 margin{1.2, 1.2};       ///< inset of the lanes from the area's edges, x and y [m]
  bool along_longer = true;  ///< lanes along the longer side (false: along the shorter one)
};

/// The lawnmower's points, starting at the lane end nearest to `from` (so a search begins where
/// the leader is, whichever corner that is). Lanes run along the longer side of the inset area
/// (or the shorter, see along_longer); their number is the fewest that keeps neighbours at most
/// `spacing` apart, evenly spread. An area thinner than its margins collapses to its centre line.
/// Returns an empty pattern for an empty area.
Polyline lawnmower(const LawnmowerSpec& spec, P2 from);

/// Length of the lawnmower through its points [m] (for bounds on the search time).
inline double lawnmower_length(const LawnmowerSpec& spec) {
  return length(lawnmower(spec, spec.area.min));
}

}  // namespace cohort::planner
