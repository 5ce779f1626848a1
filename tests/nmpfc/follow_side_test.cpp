// The way round a moving leader (side.h): which followers commit, to which way, and for how long.
#include <gtest/gtest.h>

#include <cmath>

#include "components/nmpfc/side.h"

using namespace cohort::nmpfc;

namespace {

// The leader at the origin moving along +x at 0.5 m/s; the follower at D_val, `degrees` round from
// straight behind (counterclockwise positive: towards -y first); P_val as given.
struct Case {
  CostSettings c;
  Problem p;
};

Case behind(double p_val, double degrees) {
  Case k;
  k.c.p_val = p_val;
  k.p.mode = CostMode::Follow;
  k.p.center = TargetState{Vec2(0, 0), Vec2(0.5, 0)};
  const double a = degrees * kPi / 180;
  k.p.pose = Pose{-1.2 * std::cos(a), -1.2 * std::sin(a), 0};
  k.p.n_mates = 1;
  k.p.mates[0] = Mate{k.p.center.position, k.p.center.velocity};  // the leader, as the component passes it
  return k;
}

void add_mate(Case& k, Vec2 at) {
  k.p.mates[k.p.n_mates++] = Mate{at, Vec2(0.5, 0)};
}

}  // namespace

TEST(NmpfcFollowSide, AngleFromBehindIsCounterclockwise) {
  EXPECT_NEAR(angle_from_behind(behind(-1, 10).p), 10 * kPi / 180, 1e-12);
  EXPECT_NEAR(angle_from_behind(behind(-1, -100).p), -100 * kPi / 180, 1e-12);
}

TEST(NmpfcFollowSide, OnlyAPlaceMoreThanAQuarterRoundAMovingLeader) {
  EXPECT_EQ(follow_side(behind(-1, 10).c, behind(-1, 10).p, 0), 1);  // ahead: the way it leans
  EXPECT_EQ(follow_side(behind(-1, -10).c, behind(-1, -10).p, 0), -1);
  // P_val >= 0 (beside, behind: the target-loss teams' 1, 1, 0) never commits.
  for (double p_val : {0.0, 0.5, 1.0}) {
    const Case k = behind(p_val, 10);
    EXPECT_EQ(follow_side(k.c, k.p, 0), 0) << p_val;
  }
  Case track = behind(-1, 10);
  track.p.mode = CostMode::Track;
  EXPECT_EQ(follow_side(track.c, track.p, 0), 0);
  Case slow = behind(-1, 10);
  slow.p.center.velocity = Vec2(0.25, 0);  // below moving_speed
  EXPECT_EQ(follow_side(slow.c, slow.p, 0), 0);
  const Case far = behind(-1, 70);  // beyond kSideOnAngle: (19c) leads it already
  EXPECT_EQ(follow_side(far.c, far.p, 0), 0);
}

TEST(NmpfcFollowSide, TheWayWithNoMateOrWallOnIt) {
  Case k = behind(-1, 10);
  add_mate(k, Vec2(0, -1.2));  // beside, on the counterclockwise way
  EXPECT_EQ(follow_side(k.c, k.p, 0), -1);
  add_mate(k, Vec2(0, 1.2));  // and on the other: no way round
  EXPECT_EQ(follow_side(k.c, k.p, 0), 0);
  Case w = behind(-1, -10);  // leaning clockwise, towards +y
  w.p.n_walls = 1;
  w.p.walls[0] = Wall{Vec2(0, -1), -1.5};  // the field's edge at y = 1.5: 0.3 m beyond the clockwise arc
  EXPECT_EQ(follow_side(w.c, w.p, 0), 1);
  w.p.walls[0] = Wall{Vec2(0, -1), -1.8};  // at 0.6 m (Real 3's south wall from the lane's arc): free
  EXPECT_EQ(follow_side(w.c, w.p, 0), -1);
}

TEST(NmpfcFollowSide, CommittedUntilAQuarterRoundOrPushedBack) {
  const Case k = behind(-1, 10);
  EXPECT_EQ(follow_side(k.c, k.p, -1), -1);  // kept, though it leans the other way
  const Case on = behind(-1, 85);
  EXPECT_EQ(follow_side(on.c, on.p, 1), 1);  // the place still 95 deg round
  const Case done = behind(-1, 95);
  EXPECT_EQ(follow_side(done.c, done.p, 1), 0);  // (19c) alone from here
  const Case back = behind(-1, -65);
  EXPECT_EQ(follow_side(back.c, back.p, 1), 0);  // pushed back beyond kSideGiveUp
}
