// Line-of-sight occlusion: is the segment from the camera to the target blocked by a teammate or
// an obstacle? The geometry (libccd) is the shared components/geometry/shapes.h, as the plant's.
#pragma once

#include <vector>

namespace cohort::vision {

/// Something that can hide the target: a disc (teammate, round obstacle) or a box.
struct Blocker {
  bool box = false;       ///< false: disc of radius sx; true: box of full sizes sx, sy turned by theta
  double x = 0, y = 0;    ///< centre [m]
  double sx = 0, sy = 0;  ///< [m]
  double theta = 0;       ///< [rad]
  static Blocker disc(double x, double y, double r) { return {false, x, y, r, 0, 0}; }
  static Blocker rect(double x, double y, double sx, double sy, double theta) {
    return {true, x, y, sx, sy, theta};
  }
};

/// Whether the segment (ax, ay) - (bx, by) passes through blocker k (touching counts).
bool crosses(double ax, double ay, double bx, double by, const Blocker& k);

/// Whether any of the blockers crosses the segment.
bool blocked(double ax, double ay, double bx, double by, const std::vector<Blocker>& blockers);

}  // namespace cohort::vision
