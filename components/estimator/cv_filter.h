// A constant-velocity Kalman filter for a planar point: state [x, y, vx, vy].
#pragma once

#include <Eigen/Dense>

namespace cohort::estimation {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;
using Vec4 = Eigen::Vector4d;
using Mat4 = Eigen::Matrix4d;

class CvFilter {
 public:
  /// Starts at position z with covariance r, at rest with velocity standard deviation v_sigma [m/s].
  void reset(const Vec2& z, const Mat2& r, double v_sigma);
  /// Predicts dt [s] ahead: white acceleration noise of spectral density q [m^2/s^3] and a
  /// velocity that decays at `decay` [1/s] (0: constant velocity; the ball's friction otherwise).
  void predict(double dt, double q, double decay);
  /// Squared Mahalanobis distance of a position measurement z with covariance r.
  double mahalanobis2(const Vec2& z, const Mat2& r) const;
  /// Fuses a position measurement z with covariance r [m^2] (Joseph form).
  void update(const Vec2& z, const Mat2& r);

  const Vec4& x() const { return x_; }
  const Mat4& P() const { return P_; }
  Vec2 position() const { return x_.head<2>(); }
  Vec2 velocity() const { return x_.tail<2>(); }
  Mat2 position_covariance() const { return P_.topLeftCorner<2, 2>(); }

 private:
  Vec4 x_ = Vec4::Zero();
  Mat4 P_ = Mat4::Identity();
};

}  // namespace cohort::estimation
