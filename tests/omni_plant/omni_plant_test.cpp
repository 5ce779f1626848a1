// The omni_plant component through the Harness: command selection, timeouts, publishing.
#include "components/omni_plant/omni_plant.h"

#include <gtest/gtest.h>

#include <cmath>

#include "framework/core/testing.h"

namespace cohort {
namespace {

ParamValues two_robots() {
  return {{"robots", Table{{1, -2.0, 0.0, 0.0}, {2, 2.0, 0.0, 0.0}}},
          {"ball_position", std::vector<double>{0.0, 1.0}}};
}

msgs::BodyVelocity cmd(int id, double v) {
  msgs::BodyVelocity c;
  c.id = id;
  c.v = v;
  return c;
}

TEST(OmniPlant, PublishesTheInitialWorldAtTimeZero) {
  auto h = Harness::of<OmniPlant>(two_robots());
  EXPECT_FALSE(h.schema().feedthrough);
  h.step(0.0);
  const auto* team = h.out<msgs::TeamStates>("states");
  ASSERT_NE(team, nullptr);
  ASSERT_EQ(team->robots.size(), 2u);
  EXPECT_EQ(team->robots[1].id, 2);
  EXPECT_DOUBLE_EQ(team->robots[1].pose.x, 2.0);
  const auto* ball = h.out<msgs::BallTruth>("ball");
  ASSERT_NE(ball, nullptr);
  EXPECT_TRUE(ball->present);
  EXPECT_DOUBLE_EQ(ball->position.y, 1.0);
  const auto* log = h.out<msgs::CollisionLog>("collisions");
  ASSERT_NE(log, nullptr);
  EXPECT_EQ(log->total, 0u);
  ASSERT_NE(h.out<msgs::Obstacles>("obstacles"), nullptr);
}

TEST(OmniPlant, HoldsTheNewestCommandOfAllConnections) {
  ParamValues p = two_robots();
  p["command_timeout"] = 0.0;  // never
  auto h = Harness::of<OmniPlant>(p);
  h.step(0.0);
  h.set("commands", cmd(1, 1.0), 0);  // controller A, stamped at t = 0
  h.step(0.01);
  h.set("commands", cmd(1, -1.0), 1);  // controller B takes over at t = 0.01
  h.run(200);                          // A's older sample stays on its connection
  const auto* team = h.out<msgs::TeamStates>("states");
  EXPECT_NEAR(team->robots[0].velocity.vx, -1.0, 1e-3);
  EXPECT_NEAR(team->robots[1].velocity.vx, 0.0, 1e-12);  // never commanded
}

TEST(OmniPlant, StopsARobotWhoseCommandsTimedOut) {
  ParamValues p = two_robots();
  p["command_timeout"] = 0.3;
  auto h = Harness::of<OmniPlant>(p);
  h.step(0.0);
  h.set("commands", cmd(2, 1.0));
  h.run(20);  // 0.2 s: still fresh
  EXPECT_GT(h.out<msgs::TeamStates>("states")->robots[1].velocity.vx, 0.4);
  h.run(100);  // 1.2 s: timed out at 0.3 s, stopped since
  EXPECT_NEAR(h.out<msgs::TeamStates>("states")->robots[1].velocity.vx, 0.0, 1e-3);
  EXPECT_GT(h.warnings("velocity command timed out: robot stopped"), 0u);
}

TEST(OmniPlant, IntegratesFromThePreviousStepWithTheHeldCommand) {
  ParamValues p = two_robots();
  p["max_acceleration"] = 100.0;
  p["motor_time_constant"] = 0.001;
  auto h = Harness::of<OmniPlant>(p);
  h.step(0.0);
  h.set("commands", cmd(1, 1.0));
  h.step(0.5);
  // Almost instant motor: about 0.5 m in the 0.5 s since the previous step.
  EXPECT_NEAR(h.out<msgs::TeamStates>("states")->robots[0].pose.x, -2.0 + 0.5, 0.01);
  EXPECT_DOUBLE_EQ(h.out<msgs::TeamStates>("states")->robots[0].stamp, 0.5);
}

TEST(OmniPlant, IgnoresCommandsForUnknownRobotsAndNonFiniteOnes) {
  auto h = Harness::of<OmniPlant>(two_robots());
  h.step(0.0);
  h.set("commands", cmd(9, 1.0), 0);
  h.set("commands", cmd(2, std::nan("")), 1);
  h.run(10);
  EXPECT_GT(h.warnings("command for a robot id the plant does not have"), 0u);
  EXPECT_GT(h.warnings("non-finite velocity command ignored"), 0u);
  EXPECT_NEAR(h.out<msgs::TeamStates>("states")->robots[1].pose.x, 2.0, 1e-12);
}

TEST(OmniPlant, PublishesCollisionsWhenTheyBegin) {
  ParamValues p = two_robots();
  p["robots"] = Table{{1, -0.6, 0.0, 0.0}, {2, 0.6, 0.0, 3.14159265358979}};
  auto h = Harness::of<OmniPlant>(p);
  h.step(0.0);
  h.set("commands", cmd(1, 1.0), 0);
  h.set("commands", cmd(2, 1.0), 1);
  const auto before = h.writes("collisions");
  h.run(100);
  const auto* log = h.out<msgs::CollisionLog>("collisions");
  EXPECT_EQ(log->total, 1u);
  ASSERT_EQ(log->recent.size(), 1u);
  EXPECT_EQ(log->recent[0].a, 1);
  EXPECT_EQ(log->recent[0].b, 2);
  EXPECT_EQ(h.writes("collisions"), before + 1);
}

TEST(OmniPlant, PublishesItsObstacles) {
  ParamValues p = two_robots();
  p["obstacles"] = Table{{0.0, -3.0, 0.5}};
  p["boxes"] = Table{{4.0, 3.0, 1.0, 2.0, 0.5}};
  auto h = Harness::of<OmniPlant>(p);
  h.step(0.0);
  const auto* obs = h.out<msgs::Obstacles>("obstacles");
  ASSERT_EQ(obs->discs.size(), 1u);
  EXPECT_DOUBLE_EQ(obs->discs[0].radius, 0.5);
  const auto* boxes = h.out<msgs::Boxes>("boxes");
  ASSERT_EQ(boxes->items.size(), 1u);
  EXPECT_DOUBLE_EQ(boxes->items[0].size_y, 2.0);
  EXPECT_DOUBLE_EQ(boxes->items[0].theta, 0.5);
}

TEST(OmniPlant, RejectsBadParametersWithAClearMessage) {
  ParamValues p = two_robots();
  p["robots"] = Table{{1, 0.0, 0.0, 0.0}, {1, 3.0, 0.0, 0.0}};
  try {
    Harness::of<OmniPlant>(p);
    FAIL() << "duplicate ids accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("repeats"), std::string::npos) << e.what();
  }
  ParamValues q = two_robots();
  q["ball_position"] = std::vector<double>{1.0};
  EXPECT_THROW(Harness::of<OmniPlant>(q), std::invalid_argument);
}

}  // namespace
}  // namespace cohort
