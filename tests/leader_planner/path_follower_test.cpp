// The path_follower component: the command protocol with the NMPFC, and what it commands.
#include <gtest/gtest.h>

#include <cmath>

#include "components/leader_planner/path_follower.h"
#include "framework/core/testing.h"

using namespace cohort;

namespace {

msgs::TeamStates team_with(double x, double y, double theta, double vx = 0) {
  msgs::TeamStates team;
  msgs::RobotState r;
  r.id = 2;
  r.pose = {x, y, theta};
  r.velocity = {vx, 0, 0};
  team.robots.push_back(r);
  msgs::RobotState o;
  o.id = 1;
  team.robots.push_back(o);
  return team;
}

msgs::Mode mode(msgs::FormationMode m, int leader) {
  msgs::Mode x;
  x.robot_id = 2;
  x.formation = m;
  x.leader_id = leader;
  return x;
}

msgs::Path straight(double stamp, std::uint32_t revision = 1, int robot = 2) {
  msgs::Path p;
  p.robot_id = robot;
  p.revision = revision;
  p.stamp = stamp;
  p.points.push_back({0, 0});
  p.points.push_back({10, 0});
  return p;
}

}  // namespace

TEST(PathFollowerComponent, CommandsOnlyTheSearchingLeader) {
  auto h = Harness::of<PathFollower>({{"id", std::int64_t{2}}});
  h.set("team", team_with(0, 0, 0));
  h.set("path", straight(0));
  h.set("mode", mode(msgs::FormationMode::Track, 2));
  h.step(0.0);
  EXPECT_EQ(h.writes("cmd"), 0u);
  h.set("mode", mode(msgs::FormationMode::Follow, 1));
  h.step();
  EXPECT_EQ(h.writes("cmd"), 0u);
  h.set("mode", mode(msgs::FormationMode::Follow, 2));
  h.set("path", straight(0.04));  // planned at this tick, as the planner does on the switch
  h.step(0.04);
  ASSERT_EQ(h.writes("cmd"), 1u);
  const msgs::BodyVelocity* c = h.out<msgs::BodyVelocity>("cmd");
  EXPECT_EQ(c->id, 2);
  EXPECT_NEAR(c->v, 1.0 * 0.02, 1e-12);  // one step of 1 m/s^2 at 50 Hz
  h.set("mode", mode(msgs::FormationMode::Track, 2));
  h.step();
  EXPECT_EQ(h.writes("cmd"), 1u);  // silent again: the NMPFC drives
}

TEST(PathFollowerComponent, SpeedParameterCapsTheCruise) {
  auto h = Harness::of<PathFollower>({{"id", std::int64_t{2}}, {"speed", 0.5}});
  h.set("mode", mode(msgs::FormationMode::Follow, 2));
  h.set("path", straight(0));
  double x = 0, v = 0, peak = 0;
  for (int i = 0; i < 300; ++i) {
    h.set("team", team_with(x, 0, 0, v));
    h.step(i * 0.02);
    v = h.out<msgs::BodyVelocity>("cmd")->v;
    peak = std::fmax(peak, v);
    x += v * 0.02;
  }
  EXPECT_NEAR(peak, 0.5, 1e-9);
  EXPECT_GT(x, 2.5);
}

TEST(PathFollowerComponent, IgnoresStaleAndForeignPaths) {
  auto h = Harness::of<PathFollower>({{"id", std::int64_t{2}}});
  h.set("team", team_with(0, 0, 0));
  h.set("mode", mode(msgs::FormationMode::Track, 2));
  h.set("path", straight(0.0));  // from an earlier search
  h.step(0.5);
  h.set("mode", mode(msgs::FormationMode::Follow, 2));
  h.step(0.52);
  EXPECT_DOUBLE_EQ(h.out<msgs::BodyVelocity>("cmd")->v, 0.0);  // holds still: no current path
  h.set("path", straight(0.52, 2, 3));
  h.step(0.54);
  EXPECT_DOUBLE_EQ(h.out<msgs::BodyVelocity>("cmd")->v, 0.0);
  EXPECT_EQ(h.warnings("path_follower: path is for another robot, ignored"), 1u);
  h.set("path", straight(0.54, 3));
  h.step(0.56);
  EXPECT_GT(h.out<msgs::BodyVelocity>("cmd")->v, 0.0);
}

TEST(PathFollowerComponent, StartsFromTheMeasuredVelocity) {
  auto h = Harness::of<PathFollower>({{"id", std::int64_t{2}}});
  h.set("team", team_with(0, 0, 0, 0.8));  // the NMPFC left it moving at 0.8 m/s
  h.set("mode", mode(msgs::FormationMode::Follow, 2));
  h.set("path", straight(0.0));
  h.step(0.0);
  EXPECT_NEAR(h.out<msgs::BodyVelocity>("cmd")->v, 0.82, 1e-12);
}

TEST(PathFollowerComponent, RejectsCornerSpeedAboveCruise) {
  EXPECT_THROW(
      Harness::of<PathFollower>({{"id", std::int64_t{2}}, {"speed", 0.5}, {"min_corner_speed", 0.6}}),
      std::invalid_argument);
}
