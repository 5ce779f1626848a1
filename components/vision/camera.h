// The omnidirectional camera of one robot: what it reports of the target in one frame.
//
// The observation is [d, phi] (distance, bearing from the robot's +x axis) with Gaussian noise of
// eq. 16 when noise is on, projected into the world through the robot's pose; its covariance is
// eq. 17 rotated into the world at the measured distance. With noise off, no dropouts and no false
// detections the observation is exact, as in the paper's simulations.
#pragma once

#include <vector>

#include "components/vision/line_of_sight.h"
#include "components/vision/observation_model.h"
#include "components/vision/rng.h"

namespace cohort::vision {

struct CameraSettings {
  double k1 = 0.01;          ///< K1 of eq. 17 (= Ka of eq. 16) [1]
  double k2 = 0.0012;        ///< K2 of eq. 17 (= Kb + Ka Kb) [m]
  bool noise = false;        ///< draw [d, phi] from eq. 16
  double max_range = 10.0;   ///< targets farther away are not seen [m]
  bool occlusion = true;     ///< teammates and obstacles hide the target
  double dropout = 0;        ///< probability that a visible target is missed in a frame
  double false_rate = 0;     ///< probability of a false detection in a frame
  double pose_sigma = 0;     ///< localisation error of the robot's own position, when noise is on [m]
  double heading_sigma = 0;  ///< localisation error of its heading, when noise is on [rad]
};

struct Pose {
  double x = 0, y = 0, theta = 0;  ///< [m], [m], [rad]
};

/// What one frame gives.
struct Detection {
  enum class Why { Seen, Absent, OutOfRange, Occluded, Dropped, False };
  Why why = Why::Absent;
  bool visible = false;   ///< something is reported (Seen or False)
  double d = 0;           ///< measured distance [m]
  double phi = 0;         ///< measured bearing from the robot's +x axis, in (-pi, pi] [rad]
  double wx = 0, wy = 0;  ///< the measurement in the world frame [m]
  Cov cov;                ///< world-frame covariance of (wx, wy) [m^2]
};

/// One frame of robot `self` looking at the target at (tx, ty) (if present), with `blockers`
/// that may hide it (the robot itself must not be among them).
Detection observe(const CameraSettings& cam, const Pose& self, bool present, double tx, double ty,
                  const std::vector<Blocker>& blockers, Rng& rng);

}  // namespace cohort::vision
