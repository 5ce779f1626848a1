// The observation covariance model (eq. 15-17), its rotation into the world frame, and two ways
// of merging the team's covariances: the information sum of Smith and Cheeseman (what the paper
// does, right for independent estimates) and covariance intersection (for estimates whose
// correlation is unknown).
#pragma once

#include "components/nmpfc/geometry.h"

namespace cohort::nmpfc {

/// Eq. 15: covariance of a polar observation [d, phi] with distance and bearing standard
/// deviations sigma_d [m], sigma_phi [rad] and correlation rho.
Mat2 polar_covariance(double sigma_d, double sigma_phi, double rho);

/// Eq. 16: the 5dpo empirical model, diag(Ka d^2, Kb / d), d the target distance [m].
Mat2 observation_covariance(double d, double ka, double kb);

/// Eq. 17: K1 and K2 of the canonical (Cartesian) form from the Ka and Kb of eq. 16.
inline double k1_from(double ka) {
  return ka;
}
inline double k2_from(double ka, double kb) {
  return kb + ka * kb;
}

/// Eq. 17: the canonical covariance along and across the line of sight, diag(K1 d^2, K2 d) [m^2].
Mat2 canonical_covariance(double d, double k1, double k2);

/// Eq. 17 rotated into the world frame; r is the target relative to the robot (eq. 10) [m].
/// d is taken as at least d_min [m], so a robot on top of the target has a finite covariance.
Mat2 world_covariance(const Vec2& r, double k1, double k2, double d_min = 1e-3);

/// The inverse of world_covariance (the information matrix) [1/m^2], in closed form.
Mat2 world_information(const Vec2& r, double k1, double k2, double d_min = 1e-3);

/// d tr(G I(r)) / dr for the information I(r) of world_information and a symmetric G.
/// With G = adj(M) this is the derivative of det(M) for M = I(r) + const.
Vec2 information_trace_gradient(const Vec2& r, const Mat2& G, double k1, double k2, double d_min = 1e-3);

/// Adjugate of a 2x2 matrix: adj(M) M = det(M) I, and d det(M) = tr(adj(M) dM).
inline Mat2 adjugate(const Mat2& m) {
  Mat2 a;
  a << m(1, 1), -m(0, 1), -m(1, 0), m(0, 0);
  return a;
}

/// A Gaussian estimate of a planar point.
struct Estimate {
  Vec2 mean = Vec2::Zero();     ///< [m]
  Mat2 cov = Mat2::Identity();  ///< [m^2]
};

/// Smith-Cheeseman merge of n independent estimates: covariance (sum C_i^-1)^-1 and the
/// information-weighted mean. n >= 1; every covariance must be positive definite.
Estimate merge_information(const Estimate* estimates, int n);

/// The merged covariance alone, from n covariances (eq. after 17, Sigma_Merged).
Mat2 merge_covariances(const Mat2* covs, int n);

/// The weight omega in [0, 1] that maximises det(omega P + (1 - omega) Q) for information
/// matrices P, Q, i.e. minimises the determinant of the intersected covariance. For 2x2
/// matrices that determinant is a quadratic in omega, so the optimum is found in closed form.
double intersection_weight(const Mat2& P, const Mat2& Q);

/// Covariance intersection of two estimates with unknown correlation:
/// C^-1 = w A^-1 + (1 - w) B^-1, c = C (w A^-1 a + (1 - w) B^-1 b), w minimising det(C).
struct Intersection {
  Estimate estimate;
  double omega = 0;  ///< weight of the first estimate
};
Intersection intersect(const Estimate& a, const Estimate& b);

}  // namespace cohort::nmpfc
