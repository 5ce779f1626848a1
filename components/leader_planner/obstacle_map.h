// Collision checks of a disc robot footprint against disc and box obstacles, narrow phase by
// libccd (MPR).
//
// libccd works in 3-D, so every planar shape is extruded to the same slab |z| <= 0.5 m: two
// extruded shapes intersect exactly when their planar sections do. A straight motion of the
// footprint is checked as one convex shape, the stadium swept by the disc (segment Minkowski disc),
// so a segment is free or not with no sampling resolution to choose; a cheap bounding-circle test
// skips libccd for obstacles far from the query.
#pragma once

#include <cstdint>
#include <vector>

#include "components/geometry/obstacles.h"
#include "components/leader_planner/plane.h"

namespace cohort::planner {

/// The obstacles the footprint keeps off: the shared shapes.
using DiscObstacle = geom::Disc;
using BoxObstacle = geom::Box;

/// The walls around a field, as four boxes `thickness` [m] thick just outside `field` (their
/// inner faces on its edges), so the footprint keeps off them as off any other box.
std::vector<BoxObstacle> wall_boxes(const Rect& field, double thickness = 1.0);

class ObstacleMap {
 public:
  /// footprint: radius of the robot disc, including any clearance wanted [m].
  explicit ObstacleMap(double footprint = 0.25) : footprint_(footprint) {}

  void add(const DiscObstacle& d) { discs_.push_back(d); }
  void add(const BoxObstacle& b) { boxes_.push_back(b); }
  void clear() {
    discs_.clear();
    boxes_.clear();
  }

  /// True when the footprint centred at p touches no obstacle.
  bool point_free(P2 p) const { return segment_free(p, p); }
  /// True when the footprint moving straight from a to b touches no obstacle.
  bool segment_free(P2 a, P2 b) const;
  /// True when every segment of the polyline is free.
  bool polyline_free(const Polyline& p) const;

  /// The nearest free point to p found on rings of growing radius (steps of `step` up to
  /// `max_radius`, 16 directions each, starting along +x); returns false when none is free.
  bool nearest_free(P2 p, double step, double max_radius, P2& out) const;

  double footprint() const { return footprint_; }
  const std::vector<DiscObstacle>& discs() const { return discs_; }
  const std::vector<BoxObstacle>& boxes() const { return boxes_; }
  /// libccd queries made so far (the bounding test filters the rest).
  std::uint64_t narrow_checks() const { return narrow_checks_; }

 private:
  double footprint_;
  std::vector<DiscObstacle> discs_;
  std::vector<BoxObstacle> boxes_;
  mutable std::uint64_t narrow_checks_ = 0;
};

}  // namespace cohort::planner
