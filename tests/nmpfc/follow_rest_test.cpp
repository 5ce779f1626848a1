// Decision 9 of components/nmpfc/README.md in the kinematic loop: following a moving leader, the
// rest term fades with the leader's speed, so a follower that starts near straight behind the
// leader (the maximum of (19c) for P_val < 1, where its sideways pull is weak) still goes round to
// its place. With the full rest term (an exact 1-norm penalty of 140 on the tangential speed over
// the horizon against (19c)'s ~693 sin(phi)) it stays within ~12 degrees of straight behind.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/nmpfc/closed_loop.h"

using namespace cohort::nmpfc;
using namespace cohort::nmpfc::test;

namespace {

// Real 3's speeds: the leader at 0.5 m/s along +x, the follower at up to 0.7 m/s, starting
// `degrees` off straight behind at D_val.
LoopResult follow_from_behind(double p_val, double degrees, double duration) {
  LoopSetup s;
  s.config.limits.v_max = 0.7;
  const double a = degrees * kPi / 180;
  s.start = {{-1.2 * std::cos(a), 1.2 * std::sin(a), 0.0}, {0, 0, 0}};
  s.leader = 1;
  s.p_val = {p_val, 0.0};
  s.leader_velocity = [](double) { return Vec2(0.5, 0); };
  s.duration = duration;
  return run_loop(s);
}

double inner_product(const LoopResult& r) {  // (19c)'s u . V~, follower minus leader
  return (r.final_pose[0].position() - r.final_pose[1].position()).normalized().x();
}

}  // namespace

TEST(NmpfcFollowRest, AFollowerNearlyBehindGoesRoundBeside) {
  const LoopResult r = follow_from_behind(0.0, 8.0, 12.0);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_NEAR(r.final_distance[0], 1.2, 0.1);
  EXPECT_NEAR(inner_product(r), 0.0, 0.3) << "still behind the leader";
}

TEST(NmpfcFollowRest, AFollowerNearlyBehindGetsAhead) {
  // From straight behind to u.V~ = 0.7 takes at least 11.5 s at these speeds (the leader's
  // 0.5 m/s leaves 0.2-0.49 m/s relative along the circle).
  const LoopResult r = follow_from_behind(-1.0, 8.0, 20.0);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_NEAR(r.final_distance[0], 1.2, 0.1);
  EXPECT_NEAR(inner_product(r), 1.0, 0.3) << "not ahead of the leader";
}
