// team_dropout and cmd_dropout: what a silent robot's mates (and its plant) still receive.
#include <gtest/gtest.h>

#include "components/mode_switch/link_dropout.h"
#include "framework/core/testing.h"

using namespace cohort;

namespace {

msgs::TeamStates team_at(double t) {
  msgs::TeamStates team;
  for (int id = 1; id <= 3; ++id) {
    msgs::RobotState r;
    r.id = id;
    r.pose.x = t * id;
    r.stamp = t;
    team.robots.push_back(r);
  }
  return team;
}

}  // namespace

TEST(TeamDropout, DropsTheSilentRobotOnItsWindow) {
  auto h = Harness::of<TeamDropout>({{"robot", std::int64_t{2}}, {"at", 1.0}, {"until", 2.0}});
  for (double t : {0.5, 1.0, 1.5, 2.0}) {
    h.set("states", team_at(t));
    h.step(t);
    const msgs::TeamStates* out = h.out<msgs::TeamStates>("states");
    ASSERT_NE(out, nullptr);
    const bool quiet = t >= 1.0 && t < 2.0;
    EXPECT_EQ(out->robots.size(), quiet ? 2u : 3u) << t;
    EXPECT_EQ(out->find(2) != nullptr, !quiet) << t;
    ASSERT_NE(out->find(3), nullptr);
    EXPECT_DOUBLE_EQ(out->find(3)->stamp, t);
  }
}

TEST(TeamDropout, FreezeRepeatsTheLastStateHeard) {
  auto h =
      Harness::of<TeamDropout>({{"robot", std::int64_t{1}}, {"at", 1.0}, {"style", std::string("freeze")}});
  h.set("states", team_at(0.9));
  h.step(0.9);
  h.set("states", team_at(3.0));
  h.step(3.0);
  const msgs::RobotState* r = h.out<msgs::TeamStates>("states")->find(1);
  ASSERT_NE(r, nullptr);
  EXPECT_DOUBLE_EQ(r->stamp, 0.9);
  EXPECT_DOUBLE_EQ(r->pose.x, 0.9);
  EXPECT_THROW(Harness::of<TeamDropout>({{"robot", std::int64_t{1}}, {"at", 2.0}, {"until", 1.0}}),
               std::invalid_argument);
}

TEST(CmdDropout, RelaysEachCommandOnceOutsideTheWindow) {
  auto h = Harness::of<CmdDropout>({{"at", 1.0}});
  msgs::BodyVelocity c;
  c.id = 4;
  c.v = 0.5;
  h.set("commands", c);
  h.step(0.5);
  EXPECT_EQ(h.writes("commands"), 1u);
  EXPECT_DOUBLE_EQ(h.out<msgs::BodyVelocity>("commands")->v, 0.5);
  h.step(0.6);  // nothing new published
  EXPECT_EQ(h.writes("commands"), 1u);
  h.set("commands", c);
  h.step(1.0);  // silent from here on
  EXPECT_EQ(h.writes("commands"), 1u);
}
