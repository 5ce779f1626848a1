// The constant-velocity filter and the team fusion against hand-computed values.
#include "components/estimator/target_tracker.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cohort::estimation {
namespace {

Measurement obs(int robot, double x, double y, double var) {
  Measurement m;
  m.robot = robot;
  m.z << x, y;
  m.r = Mat2::Identity() * var;
  return m;
}

TEST(CvFilter, PredictMovesWithTheVelocityAndItsDecay) {
  CvFilter f;
  f.reset(Vec2(1, 2), Mat2::Identity() * 0.01, 1.0);
  f.predict(1.0, 0.0, 0.0);
  EXPECT_NEAR(f.position().x(), 1.0, 1e-12);  // at rest
  // Velocity variance 1 feeds the position variance: 0.01 + 1 * 1^2.
  EXPECT_NEAR(f.position_covariance()(0, 0), 1.01, 1e-12);
}

TEST(CvFilter, EqualUncertaintiesMeetHalfway) {
  CvFilter f;
  f.reset(Vec2(0, 0), Mat2::Identity() * 0.04, 0.1);
  f.update(Vec2(1, 0), Mat2::Identity() * 0.04);
  EXPECT_NEAR(f.position().x(), 0.5, 1e-12);
  EXPECT_NEAR(f.position_covariance()(0, 0), 0.02, 1e-12);
  EXPECT_NEAR(f.mahalanobis2(Vec2(0.5, 0.3), Mat2::Identity() * 0.07), 0.09 / 0.09, 1e-12);
}

TEST(CvFilter, DecayingVelocityIntegratesToTheFrictionDistance) {
  // x(dt) = x0 + v0 (1 - exp(-k dt)) / k for a velocity decaying at k.
  CvFilter f;
  f.reset(Vec2(0, 0), Mat2::Identity() * 1e-6, 1.0);
  f.update(Vec2(0, 0), Mat2::Identity() * 1e-6);
  for (int i = 1; i <= 100; ++i) {  // learn v = 1 m/s along x
    f.predict(0.01, 1e-4, 0.0);
    f.update(Vec2(0.01 * i, 0), Mat2::Identity() * 1e-6);
  }
  ASSERT_NEAR(f.velocity().x(), 1.0, 1e-3);
  const double x0 = f.position().x();
  f.predict(2.0, 0.0, 0.5);
  EXPECT_NEAR(f.position().x() - x0, f.velocity().x() / std::exp(-0.5 * 2.0) * (1 - std::exp(-1.0)) / 0.5,
              1e-9);
  EXPECT_NEAR(f.velocity().x(), 1.0 * std::exp(-1.0), 2e-3);
}

TEST(MergeCovariances, IsTheInformationSum) {
  const Mat2 m = merge_covariances({Mat2::Identity() * 0.01, Mat2::Identity() * 0.04});
  EXPECT_NEAR(m(0, 0), 1.0 / (100 + 25), 1e-15);
  Mat2 a, b;
  a << 0.04, 0, 0, 0.0024;  // along x
  b << 0.0024, 0, 0, 0.04;  // along y
  const Mat2 c = merge_covariances({a, b});
  const double s = 1.0 / (1 / 0.04 + 1 / 0.0024);
  EXPECT_NEAR(c(0, 0), s, 1e-15);
  EXPECT_NEAR(c(1, 1), s, 1e-15);
  EXPECT_NEAR(c.determinant(), s * s, 1e-15);
  EXPECT_TRUE(merge_covariances({}).isZero());
}

TEST(TargetTracker, ConvergesOnAStaticTarget) {
  TargetTracker t;
  for (int i = 0; i <= 50; ++i) {
    const TrackerOutput& o = t.step(0.04 * i, {obs(1, 1.0, -2.0, 0.01), obs(2, 1.0, -2.0, 0.02)});
    EXPECT_TRUE(o.visible);
    EXPECT_EQ(o.fused, 2);
  }
  EXPECT_NEAR(t.output().position.x(), 1.0, 1e-9);
  EXPECT_NEAR(t.output().position.y(), -2.0, 1e-9);
  EXPECT_NEAR(t.output().velocity.norm(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(t.output().time_since_seen, 0.0);
  EXPECT_NEAR(t.output().merged(0, 0), 1.0 / (1 / 0.010001 + 1 / 0.020001), 1e-12);  // with min_variance
}

TEST(TargetTracker, LearnsAConstantVelocity) {
  TargetTracker t;
  for (int i = 0; i <= 100; ++i) t.step(0.04 * i, {obs(1, 0.5 * 0.04 * i, 0.2 * 0.04 * i, 0.01)});
  EXPECT_NEAR(t.output().velocity.x(), 0.5, 0.02);
  EXPECT_NEAR(t.output().velocity.y(), 0.2, 0.02);
  EXPECT_NEAR(t.output().position.x(), 2.0, 0.02);
}

TEST(TargetTracker, BestBallFollowsTheMostCertainObserverFusedWeighsThemAll) {
  TrackerSettings s;
  s.mode = Mode::BestBall;
  TargetTracker best(s);
  s.mode = Mode::Fused;
  TargetTracker fused(s);
  for (int i = 0; i <= 200; ++i) {
    const std::vector<Measurement> m = {obs(1, 0.0, 0.0, 0.01), obs(2, 0.1, 0.0, 0.04)};
    best.step(0.04 * i, m);
    fused.step(0.04 * i, m);
  }
  EXPECT_EQ(best.output().fused, 1);
  EXPECT_EQ(fused.output().fused, 2);
  EXPECT_NEAR(best.output().position.x(), 0.0, 1e-3);
  // Information-weighted mean: 0.1 * (1/0.04) / (1/0.01 + 1/0.04) = 0.02.
  EXPECT_NEAR(fused.output().position.x(), 0.02, 1e-3);
  // Sigma_Merged is the same for both: it describes the observations, not the choice.
  EXPECT_NEAR(best.output().merged(0, 0), fused.output().merged(0, 0), 1e-12);
}

TEST(TargetTracker, IgnoresASingleWildObservation) {
  TargetTracker t;
  for (int i = 0; i <= 50; ++i) t.step(0.04 * i, {obs(1, 1.0, 2.0, 0.01), obs(2, 1.0, 2.0, 0.01)});
  const TrackerOutput& o = t.step(2.04, {obs(1, 1.0, 2.0, 0.01), obs(3, 5.0, 5.0, 0.01)});
  EXPECT_EQ(o.rejected, 1);
  EXPECT_EQ(o.fused, 1);
  EXPECT_NEAR(o.position.x(), 1.0, 1e-3);
  EXPECT_NEAR(o.position.y(), 2.0, 1e-3);
  // Alone in its frame, too: the estimate coasts.
  const TrackerOutput& p = t.step(2.08, {obs(3, -4.0, 0.0, 0.01)});
  EXPECT_EQ(p.rejected, 1);
  EXPECT_NEAR(p.position.x(), 1.0, 1e-3);
  EXPECT_FALSE(p.restarted);
}

TEST(TargetTracker, AWildObservationCannotSeedTheFilter) {
  TargetTracker t;
  const TrackerOutput& o =
      t.step(0.0, {obs(3, 5.0, 5.0, 0.001), obs(1, 1.0, 2.0, 0.01), obs(2, 1.01, 2.0, 0.01)});
  EXPECT_EQ(o.rejected, 1);
  EXPECT_NEAR(o.position.x(), 1.005, 1e-3);
}

TEST(TargetTracker, RestartsWhenTheTargetJumped) {
  TrackerSettings s;
  s.reinit_after = 0.19;
  TargetTracker t(s);
  for (int i = 0; i <= 50; ++i) t.step(0.04 * i, {obs(1, 0.0, 0.0, 0.01)});
  bool restarted = false;
  int steps = 0;
  for (int i = 51; i <= 70 && !restarted; ++i, ++steps)
    restarted = t.step(0.04 * i, {obs(1, 3.0, 0.0, 0.01)}).restarted;
  EXPECT_TRUE(restarted);
  EXPECT_EQ(steps, 6);  // rejected from t = 2.04 on, restarted at 2.24, once 0.19 s of rejections passed
  EXPECT_NEAR(t.output().position.x(), 3.0, 1e-9);
}

TEST(TargetTracker, LosesTheTargetAfterTheTimeout) {
  TargetTracker t;
  t.step(0.0, {obs(1, 0.0, 0.0, 0.01)});
  EXPECT_TRUE(t.step(0.5, {}).visible);
  const TrackerOutput& o = t.step(1.5, {});
  EXPECT_FALSE(o.visible);
  EXPECT_NEAR(o.time_since_seen, 1.5, 1e-12);
  TargetTracker never;
  EXPECT_FALSE(never.step(1.0, {}).initialized);
  EXPECT_FALSE(never.output().visible);
}

}  // namespace
}  // namespace cohort::estimation
