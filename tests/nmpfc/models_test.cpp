// The paper's models (eq. 3-17) and the covariance merges against values computed by hand.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <random>

#include "components/nmpfc/covariance.h"
#include "components/nmpfc/models.h"

using namespace cohort::nmpfc;

TEST(NmpfcModels, OmniStepRotatesTheBodyCommandByTheNewHeading) {
  // Eq. 3-4: theta' = 0.5 + 0.1 * 2 = 0.7; (vx, vy) = R(0.7) (1, 0.5).
  // cos 0.7 = 0.7648421873, sin 0.7 = 0.6442176872:
  // vx = 0.7648421873 - 0.5 * 0.6442176872 = 0.4427333437, vy = 0.6442176872 + 0.5 * 0.7648421873
  // = 1.0266387809
  const Pose n = step_pose(Pose{1, 2, 0.5}, BodyCmd{1, 0.5, 2}, 0.1);
  EXPECT_NEAR(n.theta, 0.7, 1e-15);
  EXPECT_NEAR(n.x, 1.04427333437, 1e-10);
  EXPECT_NEAR(n.y, 2.10266387809, 1e-10);
}

TEST(NmpfcModels, BodyAndWorldVelocitiesAreInverse) {
  const Vec2 w = world_velocity(BodyCmd{0.3, -0.7, 0}, 2.0);
  const BodyCmd b = body_command(w, 0.4, 2.0);
  EXPECT_NEAR(b.v, 0.3, 1e-15);
  EXPECT_NEAR(b.vn, -0.7, 1e-15);
  EXPECT_EQ(b.w, 0.4);
  // Facing +y (theta = pi/2), forward is +y and left is -x.
  const Vec2 f = world_velocity(BodyCmd{1, 2, 0}, kPi / 2);
  EXPECT_NEAR(f.x(), -2, 1e-15);
  EXPECT_NEAR(f.y(), 1, 1e-15);
}

TEST(NmpfcModels, TargetFrictionDecaysVelocityThenMoves) {
  // Eq. 6-7: v' = 0.9 (1, 2) = (0.9, 1.8); p' = (0, 0) + 0.1 v' = (0.09, 0.18).
  const TargetState n = step_target(TargetState{Vec2(0, 0), Vec2(1, 2)}, 0.9, 0.1);
  EXPECT_NEAR(n.velocity.x(), 0.9, 1e-15);
  EXPECT_NEAR(n.velocity.y(), 1.8, 1e-15);
  EXPECT_NEAR(n.position.x(), 0.09, 1e-15);
  EXPECT_NEAR(n.position.y(), 0.18, 1e-15);
}

TEST(NmpfcModels, RelativeGeometry) {
  const Vec2 u = velocity_direction(Vec2(3, 4));  // eq. 8
  EXPECT_NEAR(u.x(), 0.6, 1e-15);
  EXPECT_NEAR(u.y(), 0.8, 1e-15);
  EXPECT_EQ(velocity_direction(Vec2(0, 0)), Vec2(0, 0));
  EXPECT_EQ(target_relative(Vec2(1, 5), Vec2(3, 2)), Vec2(-2, 3));  // eq. 10: target - robot
  const Vec2 d = target_direction(Vec2(4, 6), Vec2(1, 2));          // eq. 11: (3, 4) / 5
  EXPECT_NEAR(d.x(), 0.6, 1e-15);
  EXPECT_NEAR(d.y(), 0.8, 1e-15);
  EXPECT_EQ(target_direction(Vec2(1, 1), Vec2(1, 1)), Vec2(0, 0));
  EXPECT_NEAR(target_bearing(Vec2(0, 0), Vec2(1, 1)), -3 * kPi / 4, 1e-15);  // eq. 12
  EXPECT_EQ(relative_to(Vec2(1, 5), Vec2(3, 2)), Vec2(-2, 3));               // eq. 13-14: robot - other
}

TEST(NmpfcModels, AngleWrap) {
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-15);
  EXPECT_NEAR(wrap_angle(-3 * kPi / 2), kPi / 2, 1e-15);
  EXPECT_NEAR(wrap_angle(kPi), kPi, 1e-15);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-15);  // (-pi, pi]
  EXPECT_NEAR(wrap_angle(7 * kPi + 0.1), -kPi + 0.1, 1e-12);
  // delta across the +-pi seam is the short way round.
  EXPECT_NEAR(angle_diff(kPi - 0.1, -kPi + 0.1), -0.2, 1e-15);
  EXPECT_NEAR(angle_diff(-kPi + 0.1, kPi - 0.1), 0.2, 1e-15);
}

TEST(NmpfcCovariance, ObservationAndCanonicalForms) {
  const Mat2 polar = polar_covariance(0.2, 0.1, 0.5);  // eq. 15
  EXPECT_NEAR(polar(0, 0), 0.04, 1e-15);
  EXPECT_NEAR(polar(0, 1), 0.01, 1e-15);
  EXPECT_NEAR(polar(1, 0), 0.01, 1e-15);
  EXPECT_NEAR(polar(1, 1), 0.01, 1e-15);
  const Mat2 obs = observation_covariance(2, 0.01, 0.001);  // eq. 16: diag(0.01 * 4, 0.001 / 2)
  EXPECT_NEAR(obs(0, 0), 0.04, 1e-15);
  EXPECT_NEAR(obs(1, 1), 0.0005, 1e-15);
  EXPECT_EQ(obs(0, 1), 0);
  EXPECT_EQ(k1_from(0.01), 0.01);
  EXPECT_NEAR(k2_from(0.01, 0.001), 0.00101, 1e-15);       // eq. 17: Kb + Ka Kb
  const Mat2 can = canonical_covariance(2, 0.01, 0.0012);  // diag(0.01 * 4, 0.0012 * 2)
  EXPECT_NEAR(can(0, 0), 0.04, 1e-15);
  EXPECT_NEAR(can(1, 1), 0.0024, 1e-15);
}

TEST(NmpfcCovariance, RotationIntoTheWorldFrame) {
  // Target straight up at 2 m: the line of sight is y, so y carries K1 d^2.
  const Mat2 up = world_covariance(Vec2(0, 2), 0.01, 0.0012);
  EXPECT_NEAR(up(0, 0), 0.0024, 1e-15);
  EXPECT_NEAR(up(1, 1), 0.04, 1e-15);
  EXPECT_NEAR(up(0, 1), 0, 1e-15);
  // At 45 degrees: R diag(a, c) R^T = [[(a+c)/2, (a-c)/2], [(a-c)/2, (a+c)/2]], a = 0.04, c = 0.0024.
  const Mat2 diag = world_covariance(Vec2(std::sqrt(2.0), std::sqrt(2.0)), 0.01, 0.0012);
  EXPECT_NEAR(diag(0, 0), 0.0212, 1e-15);
  EXPECT_NEAR(diag(0, 1), 0.0188, 1e-15);
  EXPECT_NEAR(diag(1, 1), 0.0212, 1e-15);
  // The closed-form information is its inverse.
  const Mat2 info = world_information(Vec2(std::sqrt(2.0), std::sqrt(2.0)), 0.01, 0.0012);
  EXPECT_LT((info * diag - Mat2::Identity()).norm(), 1e-12);
  // Below d_min the distance is clamped, so a robot on the target keeps a finite covariance.
  const Mat2 at = world_covariance(Vec2(0, 0), 0.01, 0.0012, 0.05);
  EXPECT_TRUE(std::isfinite(at.determinant()));
  EXPECT_GT(at.determinant(), 0);
}

TEST(NmpfcCovariance, InformationMergeOfTwoCrossedEstimates) {
  // diag(1, 4) and diag(4, 1): information diag(1.25, 1.25), covariance diag(0.8, 0.8);
  // mean 0.8 (diag(1, .25) (0, 0) + diag(.25, 1) (1, 1)) = (0.2, 0.8).
  const Estimate e[2] = {{Vec2(0, 0), Eigen::Vector2d(1, 4).asDiagonal()},
                         {Vec2(1, 1), Eigen::Vector2d(4, 1).asDiagonal()}};
  const Estimate m = merge_information(e, 2);
  EXPECT_NEAR(m.cov(0, 0), 0.8, 1e-15);
  EXPECT_NEAR(m.cov(1, 1), 0.8, 1e-15);
  EXPECT_NEAR(m.cov(0, 1), 0, 1e-15);
  EXPECT_NEAR(m.mean.x(), 0.2, 1e-15);
  EXPECT_NEAR(m.mean.y(), 0.8, 1e-15);
  const Mat2 covs[2] = {e[0].cov, e[1].cov};
  EXPECT_LT((merge_covariances(covs, 2) - m.cov).norm(), 1e-15);
}

TEST(NmpfcCovariance, IntersectionOfTwoCrossedEstimates) {
  // q(w) = det(w diag(1, .25) + (1 - w) diag(.25, 1)) = (.25 + .75 w)(1 - .75 w), maximal at
  // w = 0.5 where q = 0.625^2: covariance diag(1.6, 1.6), mean 1.6 * 0.5 diag(.25, 1) (1, 1).
  const Estimate a{Vec2(0, 0), Eigen::Vector2d(1, 4).asDiagonal()};
  const Estimate b{Vec2(1, 1), Eigen::Vector2d(4, 1).asDiagonal()};
  const Intersection ci = intersect(a, b);
  EXPECT_NEAR(ci.omega, 0.5, 1e-15);
  EXPECT_NEAR(ci.estimate.cov(0, 0), 1.6, 1e-14);
  EXPECT_NEAR(ci.estimate.cov(1, 1), 1.6, 1e-14);
  EXPECT_NEAR(ci.estimate.mean.x(), 0.2, 1e-14);
  EXPECT_NEAR(ci.estimate.mean.y(), 0.8, 1e-14);
  // Its determinant is the smallest over all weights.
  for (double w = 0; w <= 1.0; w += 0.01) {
    const Mat2 info = w * a.cov.inverse() + (1 - w) * b.cov.inverse();
    EXPECT_GE(info.inverse().determinant(), ci.estimate.cov.determinant() - 1e-12) << w;
  }
}

TEST(NmpfcCovariance, IntersectionEdgeCases) {
  // A much better estimate takes all the weight; an estimate with itself stays itself.
  const Estimate good{Vec2(1, 2), 0.01 * Mat2::Identity()}, poor{Vec2(5, 5), Mat2::Identity()};
  const Intersection ci = intersect(good, poor);
  EXPECT_EQ(ci.omega, 1.0);
  EXPECT_LT((ci.estimate.cov - good.cov).norm(), 1e-15);
  EXPECT_LT((ci.estimate.mean - good.mean).norm(), 1e-12);
  const Intersection self = intersect(poor, poor);
  EXPECT_LT((self.estimate.cov - poor.cov).norm(), 1e-15);
  // Never more confident than the information sum, which assumes independence.
  const Estimate c{Vec2(0, 0), Eigen::Vector2d(1, 3).asDiagonal()},
      d{Vec2(0, 0), Eigen::Vector2d(2, 0.5).asDiagonal()};
  const Estimate both[2] = {c, d};
  EXPECT_GT(intersect(c, d).estimate.cov.determinant(), merge_information(both, 2).cov.determinant());
}

TEST(NmpfcCovariance, InformationTraceGradientMatchesCentralDifferences) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int k = 0; k < 50; ++k) {
    const Vec2 r(u(gen), u(gen));
    Mat2 G;
    G << u(gen), u(gen), 0, u(gen);
    G(1, 0) = G(0, 1);
    const Vec2 g = information_trace_gradient(r, G, 0.01, 0.0012);
    const double h = 1e-6 * std::max(1.0, r.norm());
    for (int i = 0; i < 2; ++i) {
      Vec2 rp = r, rm = r;
      rp[i] += h;
      rm[i] -= h;
      const double fd = ((G * world_information(rp, 0.01, 0.0012)).trace() -
                         (G * world_information(rm, 0.01, 0.0012)).trace()) /
                        (2 * h);
      EXPECT_NEAR(g[i], fd, 1e-6 * std::max(1.0, std::fabs(fd))) << "r = " << r.transpose();
    }
  }
}
