// The approach component through the Harness: a detour while the line to the target is blocked,
// none when it is clear or the robot is not tracking, walls from its parameter.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "components/leader_planner/approach.h"
#include "framework/core/testing.h"

using namespace cohort;

namespace {

msgs::TeamStates robot_at(double x, double y) {
  msgs::TeamStates team;
  msgs::RobotState r;
  r.id = 3;
  r.pose = {x, y, 0};
  team.robots.push_back(r);
  return team;
}

msgs::TargetEstimate ball(double x, double y) {
  msgs::TargetEstimate e;
  e.visible = true;
  e.position = {x, y};
  return e;
}

msgs::Obstacles wall_of_discs() {  // x = 0, y = -2 .. 2, no gap
  msgs::Obstacles o;
  for (int k = -4; k <= 4; ++k) o.discs.push_back({{0.0, 0.5 * k}, 0.3});
  return o;
}

msgs::Mode mode(msgs::FormationMode m) {
  msgs::Mode x;
  x.robot_id = 3;
  x.formation = m;
  x.leader_id = 1;
  return x;
}

}  // namespace

TEST(ApproachComponent, ADetourWhileTheLineIsBlockedNoneWhenClear) {
  auto h = Harness::of<Approach>({{"id", std::int64_t{3}}});
  h.set("team", robot_at(-2.0, 0.0));
  h.set("target", ball(2.0, 0.0));
  h.step(0.0);
  const msgs::Detour* d = h.out<msgs::Detour>("detour");
  ASSERT_NE(d, nullptr);
  EXPECT_FALSE(d->active);  // nothing in the way
  EXPECT_EQ(d->robot_id, 3);

  h.set("obstacles", wall_of_discs());
  h.step();
  d = h.out<msgs::Detour>("detour");
  ASSERT_TRUE(d->active);
  EXPECT_NEAR(std::hypot(d->waypoint.x + 2.0, d->waypoint.y), 1.0, 1e-9);  // lookahead along the path
  EXPECT_DOUBLE_EQ(d->goal.x, 2.0);
  EXPECT_EQ(d->revision, 1u);

  h.set("mode", mode(msgs::FormationMode::Follow));  // searching: no detour, nothing planned
  h.step();
  EXPECT_FALSE(h.out<msgs::Detour>("detour")->active);
  h.set("mode", mode(msgs::FormationMode::Track));
  h.set("team", robot_at(1.0, 0.5));  // past the discs
  h.step();
  EXPECT_FALSE(h.out<msgs::Detour>("detour")->active);
}

// The field's walls close the way round: with walls at y = +-2.5 the footprint (0.4 m) cannot
// pass the discs' ends (y = +-2.3), so there is no path and no detour, and a warning says so.
TEST(ApproachComponent, WallsFromItsParameterCloseTheWayRound) {
  auto h = Harness::of<Approach>({{"id", std::int64_t{3}}, {"walls", std::vector<double>{-6, -2.5, 6, 2.5}}});
  h.set("team", robot_at(-2.0, 0.0));
  h.set("target", ball(2.0, 0.0));
  h.set("obstacles", wall_of_discs());
  h.step(0.0);
  EXPECT_FALSE(h.out<msgs::Detour>("detour")->active);
  EXPECT_EQ(h.warnings("approach: line to the target blocked and no path round found"), 1u);
  EXPECT_THROW(Harness::of<Approach>({{"id", std::int64_t{3}}, {"walls", std::vector<double>{1, 2, 3}}}),
               std::invalid_argument);
  EXPECT_THROW(Harness::of<Approach>({{"id", std::int64_t{3}}, {"area", std::vector<double>{1, 0, 0, 1}}}),
               std::invalid_argument);
}

// Obstacles from the wire are not trusted: a disc with a NaN centre and a box of negative size are
// left out with a warning, the good ones still count, so libccd and OMPL never see the bad values.
TEST(ApproachComponent, IgnoresNonFiniteAndNegativeObstaclesWithAWarning) {
  auto h = Harness::of<Approach>({{"id", std::int64_t{3}}});
  h.set("team", robot_at(-2.0, 0.0));
  h.set("target", ball(2.0, 0.0));
  msgs::Obstacles o = wall_of_discs();
  o.discs.push_back({{std::nan(""), 0.0}, 0.3});
  h.set("obstacles", o);
  msgs::Boxes b;
  b.items.push_back({{1.0, 0.0}, -1.0, 1.0, 0.0});
  h.set("boxes", b);
  h.step(0.0);
  const char* what = "approach: an obstacle with a non-finite value or a negative size was ignored";
  EXPECT_EQ(h.warnings(what), 1u);
  ASSERT_TRUE(h.out<msgs::Detour>("detour")->active) << "the good discs still block the line";

  h.set("obstacles", wall_of_discs());
  h.set("boxes", msgs::Boxes{});
  h.step();
  EXPECT_EQ(h.warnings(what), 1u) << "good input counts no further warning";
}

// With walls the planner samples the whole field, not only the searched area: the way round the
// discs (their ends at y = +-2.3) lies outside an area of y in [-2, 2] but inside the walls.
TEST(ApproachComponent, DetoursLeaveTheSearchedAreaInsideTheWalls) {
  const std::vector<double> area{-3, -2, 3, 2};
  const char* failed = "approach: line to the target blocked and no path round found";
  auto fenced = Harness::of<Approach>({{"id", std::int64_t{3}}, {"area", area}});
  auto field = Harness::of<Approach>(
      {{"id", std::int64_t{3}}, {"area", area}, {"walls", std::vector<double>{-6, -4, 6, 4}}});
  for (Harness* h : {&fenced, &field}) {
    h->set("team", robot_at(-2.0, 0.0));
    h->set("target", ball(2.0, 0.0));
    h->set("obstacles", wall_of_discs());
    h->step(0.0);
  }
  EXPECT_EQ(fenced.warnings(failed), 1u) << "no way round inside the area alone";
  EXPECT_FALSE(fenced.out<msgs::Detour>("detour")->active);
  EXPECT_EQ(field.warnings(failed), 0u);
  EXPECT_TRUE(field.out<msgs::Detour>("detour")->active);
}
