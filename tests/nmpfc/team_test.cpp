// The paper's constants scaled with the team's size (team.h), by hand for 2, 3, 5 and 10 robots,
// the mate term of a ten-robot ring with the scaled D_M and close zone, and the target's close
// zone.
#include <gtest/gtest.h>

#include <cmath>

#include "components/nmpfc/cost.h"
#include "components/nmpfc/scene.h"
#include "components/nmpfc/team.h"

using namespace cohort::nmpfc;

TEST(NmpfcTeam, RingSpacingByHand) {
  EXPECT_EQ(ring_spacing(1, 1.2), 0);
  EXPECT_NEAR(ring_spacing(2, 1.2), 2.4, 1e-12);       // opposite: the diameter
  EXPECT_NEAR(ring_spacing(3, 1.2), 2.078461, 1e-6);   // 2.4 sin 60
  EXPECT_NEAR(ring_spacing(5, 1.2), 1.410685, 1e-6);   // 2.4 sin 36
  EXPECT_NEAR(ring_spacing(10, 1.2), 0.741641, 1e-6);  // 2.4 sin 18
  EXPECT_NEAR(ring_spacing(10, 3.0), 1.854102, 1e-6);  // a wider ring: 6 sin 18
}

TEST(NmpfcTeam, ScaledConstantsByHand) {
  const CostSettings paper;  // D_M 1.5, d_close 0.8, lambda_a 300, lambda_spread 300, D_val 1.2
  // Two: the paper's distances (2.4 m apart); (18a) off, the spread term kPairSpread = 3 times.
  const CostSettings two = for_team(paper, 2);
  EXPECT_EQ(two.d_m, 1.5);
  EXPECT_EQ(two.d_close, 0.8);
  EXPECT_EQ(two.w.a, 0);
  EXPECT_EQ(two.w.spread, 900);
  // Three: exactly the paper's values (0.95 x 2.0785 = 1.9746 m is longer than 1.5 m).
  const CostSettings three = for_team(paper, 3);
  EXPECT_EQ(three.d_m, 1.5);
  EXPECT_EQ(three.d_close, 0.8);
  EXPECT_EQ(three.w.a, 300);
  EXPECT_EQ(three.w.spread, 300);
  // Four, more than the paper's team: D_M from the ring, 0.95 x 1.6971 = 1.6122 m; close zone 0.8 m.
  const CostSettings four = for_team(paper, 4);
  EXPECT_NEAR(four.d_m, 1.612203, 1e-6);
  EXPECT_EQ(four.d_close, 0.8);
  EXPECT_EQ(four.w.a, 300);
  // Five: D_M is 0.95 x the spacing 1.4107 m = 1.3402 m; the close zone (0.85 x 1.41 = 1.2 m)
  // stays 0.8 m.
  const CostSettings five = for_team(paper, 5);
  EXPECT_NEAR(five.d_m, 1.340150, 1e-6);
  EXPECT_EQ(five.d_close, 0.8);
  EXPECT_EQ(five.w.a, 300);
  // Ten: D_M 0.95 x 0.7416 = 0.7046 m, the close zone 0.85 x 0.7416 = 0.6304 m.
  const CostSettings ten = for_team(paper, 10);
  EXPECT_NEAR(ten.d_m, 0.704559, 1e-6);
  EXPECT_NEAR(ten.d_close, 0.630395, 1e-6);
  EXPECT_EQ(ten.w.a, 300);
  EXPECT_EQ(ten.w.spread, 300);
  // No ring (D_val = 0, as on a detour) or no mate: unchanged.
  CostSettings none = paper;
  none.d_val = 0;
  EXPECT_EQ(for_team(none, 10).d_m, 1.5);
  EXPECT_EQ(for_team(paper, 1).d_close, 0.8);
}

namespace {

// Robot 0 on the 1.2 m ring at angle 0 facing the still ball at the origin; mates at `angles`
// [deg] on the ring, still. The cost of standing still over the horizon (7 steps).
Terms ring_terms(const CostSettings& cs, const std::vector<double>& angles) {
  Config c;
  c.cost = cs;
  Problem p;
  p.pose = Pose{1.2, 0, kPi};
  p.center = TargetState{Vec2(0, 0), Vec2(0, 0)};
  for (double a : angles)
    p.mates[p.n_mates++] = Mate{1.2 * Vec2(std::cos(a * kPi / 180), std::sin(a * kPi / 180)), Vec2::Zero()};
  Scene s;
  prepare(c, p, s);
  Terms t;
  cost(c.cost, s, Controls::Zero(), &t);
  return t;
}

}  // namespace

TEST(NmpfcTeam, TenRobotRingMateTermByHand) {
  const CostSettings ten = for_team(CostSettings{}, 10);
  // Evenly spread: every neighbour beyond D_M, nothing costs. With the paper's D_M = 1.5 m and
  // 0.8 m close zone the two neighbours (0.7416 m) cost 510 (1 - 0.7416 / 1.5) + 2000 (1 - 0.7416 /
  // 0.8) = 257.84 + 145.90 each, the two next (1.4107 m) 510 (1 - 1.4107 / 1.5) = 30.37 each.
  std::vector<double> even;
  for (int k = 1; k < 10; ++k) even.push_back(36.0 * k);
  EXPECT_NEAR(ring_terms(ten, even).mates, 0, 1e-9);
  EXPECT_NEAR(ring_terms(CostSettings{}, even).mates, 7 * 2 * (257.8421 + 145.8980 + 30.3672), 1e-2);
  // One neighbour moved from 36 to 30 deg: 2.4 sin 15 = 0.621166 m, inside D_M and the close zone:
  // 510 (1 - 0.621166 / 0.704559) + 2000 (1 - 0.621166 / 0.630395) = 60.3647 + 29.2799 per step.
  std::vector<double> squeezed = even;
  squeezed[0] = 30;
  EXPECT_NEAR(ring_terms(ten, squeezed).mates, 7 * (60.3647 + 29.2799), 1e-3);
}

TEST(NmpfcTeam, TargetCloseZoneByHand) {
  // 0.3 m from a still target, d_close_t 0.6 m: (18b) 505 |1.2 - 0.3| + 2000 (1 - 0.3 / 0.6) per
  // step; at 0.7 m only (18b).
  Config c;
  c.cost.np = c.cost.n1 = c.cost.nc = 1;
  Problem p;
  p.pose = Pose{0, 0, 0};
  p.center = TargetState{Vec2(0.3, 0), Vec2::Zero()};
  Scene s;
  prepare(c, p, s);
  Terms t;
  cost(c.cost, s, Controls::Zero(), &t);
  EXPECT_NEAR(t.distance, 505 * 0.9 + 2000 * 0.5, 1e-9);
  p.center = TargetState{Vec2(0.7, 0), Vec2::Zero()};
  prepare(c, p, s);
  cost(c.cost, s, Controls::Zero(), &t);
  EXPECT_NEAR(t.distance, 505 * 0.5, 1e-9);
  // Following a leader there is no target: no close zone ((19d) keeps off the leader).
  p.mode = CostMode::Follow;
  p.center = TargetState{Vec2(0.3, 0), Vec2::Zero()};
  prepare(c, p, s);
  cost(c.cost, s, Controls::Zero(), &t);
  EXPECT_NEAR(t.distance, 505 * 0.9, 1e-9);
}
