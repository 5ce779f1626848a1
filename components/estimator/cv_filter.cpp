#include "components/estimator/cv_filter.h"

#include <cmath>

namespace cohort::estimation {

void CvFilter::reset(const Vec2& z, const Mat2& r, double v_sigma) {
  x_ << z, 0, 0;
  P_.setZero();
  P_.topLeftCorner<2, 2>() = r;
  P_.bottomRightCorner<2, 2>() = Mat2::Identity() * v_sigma * v_sigma;
}

void CvFilter::predict(double dt, double q, double decay) {
  if (dt <= 0) return;
  const double a = std::exp(-decay * dt);
  // Position gains the integral of the decaying velocity: (1 - a) / decay, or dt without decay.
  const double g = decay > 1e-9 ? (1 - a) / decay : dt;
  Mat4 F = Mat4::Identity();
  F(0, 2) = F(1, 3) = g;
  F(2, 2) = F(3, 3) = a;
  Mat4 Q = Mat4::Zero();
  const double q11 = q * dt * dt * dt / 3, q12 = q * dt * dt / 2, q22 = q * dt;
  for (int k = 0; k < 2; ++k) {
    Q(k, k) = q11;
    Q(k, k + 2) = Q(k + 2, k) = q12;
    Q(k + 2, k + 2) = q22;
  }
  x_ = F * x_;
  P_ = F * P_ * F.transpose() + Q;
}

double CvFilter::mahalanobis2(const Vec2& z, const Mat2& r) const {
  const Vec2 nu = z - position();
  const Mat2 S = position_covariance() + r;
  return nu.dot(S.ldlt().solve(nu));
}

void CvFilter::update(const Vec2& z, const Mat2& r) {
  const Vec2 nu = z - position();
  const Mat2 S = position_covariance() + r;
  const Eigen::Matrix<double, 4, 2> PHt = P_.leftCols<2>();
  const Eigen::Matrix<double, 4, 2> K = PHt * S.inverse();
  x_ += K * nu;
  Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
  H(0, 0) = H(1, 1) = 1;
  const Mat4 IKH = Mat4::Identity() - K * H;
  P_ = IKH * P_ * IKH.transpose() + K * r * K.transpose();
  P_ = 0.5 * (P_ + P_.transpose());
}

}  // namespace cohort::estimation
