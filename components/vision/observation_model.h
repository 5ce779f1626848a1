// The observation covariance model of the paper's omnidirectional camera (eq. 15-17).
#pragma once

namespace cohort::vision {

/// A symmetric 2x2 covariance [m^2].
struct Cov {
  double xx = 0, xy = 0, yy = 0;
  double det() const { return xx * yy - xy * xy; }
};

/// Eq. 16: variances of the polar observation [d, phi] (rho = 0 in eq. 15).
struct PolarVariances {
  double d = 0;    ///< sigma_d^2 = Ka d^2 [m^2]
  double phi = 0;  ///< sigma_phi^2 = Kb / d [rad^2]
};
PolarVariances polar_variances(double d, double ka, double kb);

/// Eq. 17: Ka and Kb of eq. 16 from the canonical constants K1 = Ka, K2 = Kb + Ka Kb.
inline double ka_from(double k1) {
  return k1;
}
inline double kb_from(double k1, double k2) {
  return k2 / (1.0 + k1);
}

/// Eq. 17 rotated into the world frame: diag(K1 d^2, K2 d) along and across the line of sight,
/// which points at `bearing` [rad] in the world. d is held at least d_min [m] so that a target
/// under the robot still has a finite, positive covariance.
Cov world_covariance(double d, double bearing, double k1, double k2, double d_min = 0.05);

}  // namespace cohort::vision
