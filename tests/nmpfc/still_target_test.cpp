// The hold of a target at rest (still_target.h): the mean of a jittering estimate at rest, and a
// kick or a jump followed at once.
#include <gtest/gtest.h>

#include "components/nmpfc/still_target.h"

using namespace cohort::nmpfc;

TEST(NmpfcStillTarget, HoldsTheMeanOfAnEstimateAtRest) {
  StillTarget h;
  const StillHold s;  // starts below 0.05 m/s, ends above 0.3 m/s or 0.15 m off, mean of 10
  // The first estimate slow enough starts the hold and is passed on as it is.
  TargetState first = hold_still(h, TargetState{Vec2(0.03, 0), Vec2(0.02, 0)}, s);
  EXPECT_TRUE(h.holding);
  EXPECT_EQ(first.position.x(), 0.03);
  EXPECT_EQ(first.velocity.x(), 0.02);
  // Then the running mean, at rest, while the estimate jitters (faster than still_speed too).
  TargetState t = hold_still(h, TargetState{Vec2(-0.03, 0), Vec2(0.2, 0)}, s);
  EXPECT_NEAR(t.position.x(), 0.0, 1e-15);  // (0.03 - 0.03) / 2
  EXPECT_EQ(t.velocity.norm(), 0);
  t = hold_still(h, TargetState{Vec2(0.06, 0.03), Vec2(0, -0.1)}, s);
  EXPECT_NEAR(t.position.x(), 0.02, 1e-15);  // (0.03 - 0.03 + 0.06) / 3
  EXPECT_NEAR(t.position.y(), 0.01, 1e-15);
  // After the window the mean is exponential, 1/10 per estimate.
  for (int k = 0; k < 7; ++k) hold_still(h, TargetState{Vec2(0.02, 0.01), Vec2::Zero()}, s);
  t = hold_still(h, TargetState{Vec2(0.12, 0.01), Vec2::Zero()}, s);
  EXPECT_NEAR(t.position.x(), 0.02 + 0.1 / 10, 1e-12);
}

TEST(NmpfcStillTarget, AKickOrAJumpIsFollowedAtOnce) {
  const StillHold s;
  StillTarget h;
  hold_still(h, TargetState{Vec2(0, 0), Vec2::Zero()}, s);
  // Faster than moving_speed: the estimate as it is, and no hold until it is slow again.
  TargetState t = hold_still(h, TargetState{Vec2(0.05, 0), Vec2(0.34, 0)}, s);
  EXPECT_FALSE(h.holding);
  EXPECT_EQ(t.position.x(), 0.05);
  EXPECT_EQ(t.velocity.x(), 0.34);
  t = hold_still(h, TargetState{Vec2(0.1, 0), Vec2(0.08, 0)}, s);
  EXPECT_FALSE(h.holding);
  EXPECT_EQ(t.velocity.x(), 0.08);
  // More than 0.15 m from the mean, however slow: followed, and held anew from there.
  hold_still(h, TargetState{Vec2(0, 0), Vec2::Zero()}, s);
  ASSERT_TRUE(h.holding);
  t = hold_still(h, TargetState{Vec2(0.2, 0), Vec2(0.01, 0)}, s);
  EXPECT_EQ(t.position.x(), 0.2);
  EXPECT_TRUE(h.holding);
  EXPECT_EQ(h.position.x(), 0.2);
}
