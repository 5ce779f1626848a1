// The component alone on the Harness: no graph, no `cohort` binary.
#include <gtest/gtest.h>

#include <cmath>

#include "ball_speed.h"
#include "framework/core/testing.h"

using ball_monitor::BallSpeed;
using ball_monitor::BallSpeedMonitor;
using cohort::msgs::BallTruth;

namespace {
BallTruth rolling(double vx, double vy) {
  BallTruth b;
  b.velocity = {vx, vy};
  return b;
}
}  // namespace

TEST(BallSpeed, WithoutFilterPassesTheSpeedOn) {
  auto h = cohort::Harness::of<BallSpeedMonitor>({{"time_constant", 0.0}});
  h.set("ball", rolling(3.0, 4.0));
  h.step(0.0);
  ASSERT_NE(h.out<BallSpeed>("speed"), nullptr);
  EXPECT_DOUBLE_EQ(h.out<BallSpeed>("speed")->raw, 5.0);
  EXPECT_DOUBLE_EQ(h.out<BallSpeed>("speed")->filtered, 5.0);
  EXPECT_TRUE(h.out<BallSpeed>("speed")->over_limit);  // default limit 3 m/s
}

TEST(BallSpeed, FilterApproachesAStepWithItsTimeConstant) {
  auto h = cohort::Harness::of<BallSpeedMonitor>({{"time_constant", 0.2}, {"limit", 10.0}});
  h.set("ball", rolling(1.0, 0.0));
  h.run(10);  // 10 steps at 50 Hz: one time constant
  EXPECT_NEAR(h.out<BallSpeed>("speed")->filtered, 1.0 - std::exp(-1.0), 1e-12);
  EXPECT_FALSE(h.out<BallSpeed>("speed")->over_limit);
}

TEST(BallSpeed, PublishesNothingWithoutABall) {
  auto h = cohort::Harness::of<BallSpeedMonitor>();
  h.step(0.0);
  EXPECT_EQ(h.writes("speed"), 0u);
  BallTruth removed = rolling(1.0, 0.0);
  removed.present = false;
  h.set("ball", removed);
  h.step();
  EXPECT_EQ(h.writes("speed"), 0u);
}
