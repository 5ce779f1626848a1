#include "components/nmpfc/covariance.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace cohort::nmpfc {

Mat2 polar_covariance(double sigma_d, double sigma_phi, double rho) {
  Mat2 m;
  m << sigma_d * sigma_d, rho * sigma_d * sigma_phi, rho * sigma_phi * sigma_d, sigma_phi * sigma_phi;
  return m;
}

Mat2 observation_covariance(double d, double ka, double kb) {
  Mat2 m = Mat2::Zero();
  m(0, 0) = ka * d * d;
  m(1, 1) = kb / d;
  return m;
}

Mat2 canonical_covariance(double d, double k1, double k2) {
  Mat2 m = Mat2::Zero();
  m(0, 0) = k1 * d * d;
  m(1, 1) = k2 * d;
  return m;
}

namespace {
// Unit line of sight and the clamped distance; a robot exactly on the target looks along +x.
void line_of_sight(const Vec2& r, double d_min, Vec2& u, double& d) {
  const double n = r.norm();
  u = n > 0 ? Vec2(r / n) : Vec2(1, 0);
  d = std::max(n, d_min);
}
}  // namespace

Mat2 world_covariance(const Vec2& r, double k1, double k2, double d_min) {
  Vec2 u;
  double d;
  line_of_sight(r, d_min, u, d);
  // R diag(s_along, s_across) R^T with R = [u, rot90(u)].
  const double along = k1 * d * d, across = k2 * d;
  return across * Mat2::Identity() + (along - across) * u * u.transpose();
}

Mat2 world_information(const Vec2& r, double k1, double k2, double d_min) {
  Vec2 u;
  double d;
  line_of_sight(r, d_min, u, d);
  const double a = 1.0 / (k1 * d * d), b = 1.0 / (k2 * d);
  return b * Mat2::Identity() + (a - b) * u * u.transpose();
}

Vec2 information_trace_gradient(const Vec2& r, const Mat2& G, double k1, double k2, double d_min) {
  // I = b(d) Id + c(d) u u^T with c = a - b, a = 1/(k1 d^2), b = 1/(k2 d).
  // tr(G dI) = (b' tr G + c' u^T G u) u.dr + 2 c u^T G du, du = (Id - u u^T) dr / |r|.
  const double n = r.norm();
  if (!(n > 0)) return Vec2::Zero();
  const Vec2 u = r / n;
  const double d = std::max(n, d_min);
  const double a = 1.0 / (k1 * d * d), b = 1.0 / (k2 * d), c = a - b;
  const bool radial = n >= d_min;  // below d_min the model does not change with distance
  const double db = radial ? -b / d : 0.0;
  const double dc = radial ? (-2.0 * a + b) / d : 0.0;
  const Vec2 Gu = G * u;
  const double uGu = u.dot(Gu);
  return (db * G.trace() + dc * uGu) * u + (2.0 * c / n) * (Gu - uGu * u);
}

Estimate merge_information(const Estimate* estimates, int n) {
  Mat2 info = Mat2::Zero();
  Vec2 weighted = Vec2::Zero();
  for (int i = 0; i < n; ++i) {
    const Mat2 inv = estimates[i].cov.inverse();
    info += inv;
    weighted += inv * estimates[i].mean;
  }
  Estimate e;
  e.cov = info.inverse();
  e.mean = e.cov * weighted;
  return e;
}

Mat2 merge_covariances(const Mat2* covs, int n) {
  Mat2 info = Mat2::Zero();
  for (int i = 0; i < n; ++i) info += covs[i].inverse();
  return info.inverse();
}

double intersection_weight(const Mat2& P, const Mat2& Q) {
  // q(w) = det(Q + w D), D = P - Q: q(w) = det Q + w tr(adj(Q) D) + w^2 det D.
  const Mat2 D = P - Q;
  const double q0 = Q.determinant(), q1 = (adjugate(Q) * D).trace(), q2 = D.determinant();
  auto q = [&](double w) { return q0 + w * (q1 + w * q2); };
  double best_w = 0, best = q0;
  if (q(1.0) > best) best_w = 1.0, best = q(1.0);
  if (q2 < 0) {
    const double w = -q1 / (2.0 * q2);
    if (w > 0 && w < 1 && q(w) > best) best_w = w;
  }
  return best_w;
}

Intersection intersect(const Estimate& a, const Estimate& b) {
  const Mat2 P = a.cov.inverse(), Q = b.cov.inverse();
  Intersection out;
  out.omega = intersection_weight(P, Q);
  const Mat2 info = out.omega * P + (1.0 - out.omega) * Q;
  out.estimate.cov = info.inverse();
  out.estimate.mean = out.estimate.cov * (out.omega * P * a.mean + (1.0 - out.omega) * Q * b.mean);
  return out;
}

}  // namespace cohort::nmpfc
