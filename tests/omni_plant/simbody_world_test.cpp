// The simulated world against hand-computed motion: motor lag and limits, rolling friction,
// events, contacts and collision counting.
#include "components/omni_plant/simbody_world.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cohort::plant {
namespace {

WorldSpec one_robot(double x = 0, double y = 0, double theta = 0) {
  WorldSpec s;
  s.robots = {{1, x, y, theta}};
  s.ball_x = 5;  // out of the way
  s.ball_y = 3;
  return s;
}

TEST(SimbodyWorld, StartsWhereTheSpecSaysAndStaysWithoutCommands) {
  WorldSpec s = one_robot(1.5, -2.0, 0.7);
  SimbodyWorld w(s);
  w.advance_to(0);
  EXPECT_DOUBLE_EQ(w.robot(0).x, 1.5);
  EXPECT_DOUBLE_EQ(w.robot(0).y, -2.0);
  EXPECT_DOUBLE_EQ(w.robot(0).theta, 0.7);
  w.advance_to(1.0);
  EXPECT_NEAR(w.robot(0).x, 1.5, 1e-12);
  EXPECT_NEAR(w.robot(0).theta, 0.7, 1e-12);
  EXPECT_DOUBLE_EQ(w.ball().x, 5.0);
  EXPECT_EQ(w.steps(), 200u);  // 5 ms substeps
}

TEST(SimbodyWorld, VelocityFollowsCommandThroughLagAndAccelerationLimit) {
  // Facing +y, commanded 1 m/s forward: the world velocity is along +y. With tau = 0.05 s and
  // a_max = 3 m/s^2, the demand (1 - v) / tau exceeds a_max until v = 0.85 (t = 0.2833 s):
  // v = 3 t until then, then v = 1 - 0.15 exp(-(t - 0.2833) / tau).
  const double kPi = std::acos(-1.0);
  WorldSpec s = one_robot(0, 0, kPi / 2);
  SimbodyWorld w(s);
  w.set_command(0, 1.0, 0.0, 0.0);
  w.advance_to(0.2);
  EXPECT_NEAR(w.robot(0).vy, 0.6, 0.02);
  EXPECT_NEAR(w.robot(0).vx, 0.0, 1e-9);
  w.advance_to(0.2833 + 0.05);
  EXPECT_NEAR(w.robot(0).vy, 1 - 0.15 * std::exp(-1.0), 0.02);
  w.advance_to(2.0);
  EXPECT_NEAR(w.robot(0).vy, 1.0, 1e-3);
  // Distance: 0.5 * 3 * 0.2833^2 during the ramp, then about 1 m/s less the lag's deficit.
  const double ramp = 0.5 * 3 * 0.2833 * 0.2833;
  const double expected = ramp + (2.0 - 0.2833) - 0.15 * 0.05;
  EXPECT_NEAR(w.robot(0).y, expected, 0.02);
}

TEST(SimbodyWorld, SidewaysAndTurnCommandsAreInTheBodyFrame) {
  WorldSpec s = one_robot(0, 0, 0);
  SimbodyWorld w(s);
  w.set_command(0, 0.0, 0.5, 0.0);  // left of a robot facing +x is +y
  w.advance_to(1.5);
  EXPECT_NEAR(w.robot(0).vy, 0.5, 1e-3);
  EXPECT_NEAR(w.robot(0).vx, 0.0, 1e-9);
  w.set_command(0, 0.0, 0.0, 1.0);
  w.advance_to(3.0);
  EXPECT_NEAR(w.robot(0).w, 1.0, 1e-3);
}

TEST(SimbodyWorld, CommandsAreClippedToTheRobotsLimits) {
  WorldSpec s = one_robot();
  s.max_speed = 1.0;
  s.max_turn_rate = 2.0;
  SimbodyWorld w(s);
  w.set_command(0, 3.0, 4.0, 0.0);  // 5 m/s asked, direction kept
  w.advance_to(3.0);
  EXPECT_NEAR(w.robot(0).vx, 0.6, 1e-3);
  EXPECT_NEAR(w.robot(0).vy, 0.8, 1e-3);
  w.set_command(0, 0.0, 0.0, -10.0);
  w.advance_to(6.0);
  EXPECT_NEAR(w.robot(0).w, -2.0, 1e-3);
}

TEST(SimbodyWorld, BallSlowsDownByBfcEveryFrictionPeriod) {
  WorldSpec s = one_robot(-5, -3);
  s.ball_x = 0;
  s.ball_y = 0;
  s.ball_vx = 1.0;
  s.ball_friction = 0.98;
  s.ball_friction_period = 0.04;
  SimbodyWorld w(s);
  w.advance_to(1.0);  // 25 friction periods
  EXPECT_NEAR(w.ball().vx, std::pow(0.98, 25), 2e-3);
  // x(t) = v0 (1 - exp(-rate t)) / rate
  const double rate = -std::log(0.98) / 0.04;
  EXPECT_NEAR(w.ball().x, (1 - std::exp(-rate)) / rate, 2e-3);
}

TEST(SimbodyWorld, KickTeleportAndPushHappenAtTheirTimes) {
  WorldSpec s = one_robot(-5, -3);
  s.ball_x = 0;
  s.ball_y = 0;
  s.ball_friction = 1.0;  // no friction: exact kinematics
  s.kicks = {{1.0, 0.5, 0.0}};
  s.teleports = {{2.0, 0, 1.0, 1.0, 0.0}, {2.0, 1, -4.0, 2.0, 1.0}};
  s.pushes = {{3.0, 3.5, 0, 0.45, 0.0}};  // 1 m/s^2 on the 0.45 kg ball for 0.5 s
  SimbodyWorld w(s);
  w.advance_to(0.995);
  EXPECT_DOUBLE_EQ(w.ball().vx, 0.0);
  w.advance_to(1.5);
  EXPECT_NEAR(w.ball().vx, 0.5, 1e-12);
  EXPECT_NEAR(w.ball().x, 0.25, 1e-9);
  w.advance_to(2.0);  // the teleport at exactly t = 2 is applied before this returns
  EXPECT_DOUBLE_EQ(w.ball().x, 1.0);
  EXPECT_DOUBLE_EQ(w.ball().vx, 0.0);
  EXPECT_DOUBLE_EQ(w.robot(0).x, -4.0);
  EXPECT_DOUBLE_EQ(w.robot(0).theta, 1.0);
  w.advance_to(4.0);
  EXPECT_NEAR(w.ball().vx, 0.5, 1e-9);
  // 0.5 * 1 * 0.5^2 during the push, then 0.5 m/s for 0.5 s.
  EXPECT_NEAR(w.ball().x, 1.0 + 0.125 + 0.25, 1e-2);
}

TEST(SimbodyWorld, BallCanBeRemovedAndPutBack) {
  WorldSpec s = one_robot(-5, -3);
  s.ball_vx = 1.0;
  s.ball_removals = {{1.0, 2.0, 3.0, -1.0}, {3.0, -1.0, 0.0, 0.0}};  // the second: never back
  SimbodyWorld w(s);
  w.advance_to(0.5);
  EXPECT_TRUE(w.ball_present());
  w.advance_to(1.5);
  EXPECT_FALSE(w.ball_present());
  const double parked = w.ball().x;
  w.advance_to(1.9);
  EXPECT_DOUBLE_EQ(w.ball().x, parked);
  w.advance_to(2.5);
  EXPECT_TRUE(w.ball_present());
  EXPECT_DOUBLE_EQ(w.ball().x, 3.0);
  EXPECT_DOUBLE_EQ(w.ball().vx, 0.0);
  w.advance_to(10.0);
  EXPECT_FALSE(w.ball_present());
}

TEST(SimbodyWorld, RobotsThatMeetCollideAndDoNotPassThrough) {
  WorldSpec s;
  s.robots = {{1, -1, 0, 0}, {2, 1, 0, 3.14159265358979}};
  s.ball_x = 0;
  s.ball_y = 3;
  SimbodyWorld w(s);
  w.set_command(0, 1.0, 0, 0);  // both drive forward, towards each other
  w.set_command(1, 1.0, 0, 0);
  double min_gap = 10;
  double first = -1;
  for (int k = 1; k <= 300; ++k) {
    w.advance_to(0.01 * k);
    min_gap = std::min(min_gap, w.robot(1).x - w.robot(0).x);
    for (const auto& e : w.collisions_begun()) {
      if (first < 0) first = e.time;
      EXPECT_EQ(e.a, 1);
      EXPECT_EQ(e.b, 2);
    }
  }
  // Each covers 0.75 m: 0.12 m while accelerating (until 0.283 s), the rest at about 1 m/s.
  EXPECT_NEAR(first, 0.283 + (0.75 - 0.12 + 0.0075), 0.02);
  // They bounce apart (restitution 0.5) and meet again as the motors push: a few impacts.
  EXPECT_GE(w.collisions_total(), 1u);
  EXPECT_LE(w.collisions_total(), 4u);
  EXPECT_GT(min_gap, 0.40);  // within a few centimetres of touching (0.5 m)
  EXPECT_LT(min_gap, 0.5);
  EXPECT_LT(w.robot(0).x, w.robot(1).x);
}

TEST(SimbodyWorld, CollisionEventsNameTheBodiesAndTheTime) {
  WorldSpec s;
  s.robots = {{7, 0, 0, 0}};
  s.discs = {geom::Shape::disc(1.0, 0, 0.25)};
  s.ball_x = 0;
  s.ball_y = 3;
  SimbodyWorld w(s);
  w.set_command(0, 0.5, 0, 0);
  bool seen = false;
  for (int k = 1; k <= 300 && !seen; ++k) {
    w.advance_to(0.01 * k);
    for (const auto& e : w.collisions_begun()) {
      EXPECT_EQ(e.a, 7);
      EXPECT_EQ(e.b, -1);  // static shape 0
      EXPECT_NEAR(e.distance, 0.5, 0.02);
      EXPECT_DOUBLE_EQ(e.time, 0.01 * k);
      seen = true;
    }
  }
  EXPECT_TRUE(seen);
  // The robot keeps pushing at its acceleration limit but stays outside: 30 N on the contact.
  w.advance_to(5.0);
  EXPECT_GT(w.robot(0).x, 0.5 - 0.01);
  EXPECT_EQ(w.collisions_total(), 1u);
}

double bounce_speed(double restitution) {
  WorldSpec s = one_robot(-5, -3);
  s.walls = true;
  s.ball_friction = 1.0;
  s.restitution = restitution;
  s.ball_x = 5.0;
  s.ball_vx = 1.0;
  SimbodyWorld w(s);
  w.advance_to(2.0);
  return w.ball().vx;
}

TEST(SimbodyWorld, BallBouncesOffWallWithTheRestitution) {
  EXPECT_NEAR(bounce_speed(1.0), -1.0, 0.01);
  EXPECT_NEAR(bounce_speed(0.8), -0.8, 0.12);
  EXPECT_NEAR(bounce_speed(0.5), -0.5, 0.12);
  EXPECT_NEAR(bounce_speed(0.2), -0.2, 0.2);
  EXPECT_LT(bounce_speed(0.8), bounce_speed(0.5));
  EXPECT_LT(bounce_speed(0.5), bounce_speed(0.2));
}

TEST(SimbodyWorld, WallContactIsCountedOnceWithItsTime) {
  WorldSpec s = one_robot(-5, -3);
  s.walls = true;
  s.ball_friction = 1.0;
  s.ball_x = 5.0;
  s.ball_vx = 1.0;  // the east wall is at x = 6, the ball touches it at x = 5.89
  SimbodyWorld w(s);
  w.advance_to(2.0);  // one call: contacts are still checked every other substep
  EXPECT_EQ(w.collisions_total(), 1u);
  ASSERT_EQ(w.collisions_begun().size(), 1u);
  EXPECT_EQ(w.collisions_begun()[0].b, -3);  // east wall: static shape 2 with no discs or boxes
  EXPECT_NEAR(w.collisions_begun()[0].time, 0.89, 0.011);
}

TEST(SimbodyWorld, BallPinnedIntoACornerStaysOnTheField) {
  // A robot drives the ball into the north-east corner at full speed and keeps pushing.
  const double kPi = std::acos(-1.0);
  WorldSpec s = one_robot(4.6, 2.6, kPi / 4);
  s.walls = true;
  s.max_speed = 2.0;
  s.max_acceleration = 6.0;
  s.ball_x = 5.0;
  s.ball_y = 3.0;
  SimbodyWorld w(s);
  w.set_command(0, 2.0, 0.0, 0.0);
  double worst = 0;
  for (int k = 1; k <= 500; ++k) {
    w.advance_to(0.01 * k);
    worst = std::max({worst, w.ball().x + 0.11 - 6.0, w.ball().y + 0.11 - 4.0, w.robot(0).x + 0.25 - 6.0,
                      w.robot(0).y + 0.25 - 4.0});
  }
  // Soft contacts: the pinned ball sinks a few centimetres into the walls (60 N through two
  // springs), but never through them.
  EXPECT_LT(worst, 0.1);
  EXPECT_GT(w.ball().x, 5.5);
}

TEST(SimbodyWorld, RobotPushesTheBall) {
  WorldSpec s = one_robot(-1, 0, 0);
  s.ball_x = 0;
  s.ball_y = 0;
  SimbodyWorld w(s);
  w.set_command(0, 0.5, 0, 0);
  w.advance_to(3.0);
  EXPECT_GT(w.ball().x, 0.5);  // it was hit, and rolls ahead of the robot
  EXPECT_GT(w.ball().x - w.robot(0).x, 0.25 + 0.11 - 0.02);
}

TEST(SimbodyWorld, CopyRunsOnIdentically) {
  WorldSpec s;
  s.robots = {{1, -1, 0, 0}, {2, 1, 0.1, 3.0}};
  s.ball_vx = 0.3;
  s.kicks = {{1.5, 0.0, 1.0}};
  SimbodyWorld a(s);
  a.set_command(0, 1.0, 0.2, 0.5);
  a.set_command(1, 0.8, 0, -0.3);
  a.advance_to(1.0);
  SimbodyWorld b(a);
  a.advance_to(2.5);
  b.advance_to(2.5);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_DOUBLE_EQ(a.robot(i).x, b.robot(i).x);
    EXPECT_DOUBLE_EQ(a.robot(i).theta, b.robot(i).theta);
  }
  EXPECT_DOUBLE_EQ(a.ball().vy, b.ball().vy);
  EXPECT_EQ(a.collisions_total(), b.collisions_total());
}

TEST(SimbodyWorld, BadSpecIsRejectedWithItsProblem) {
  WorldSpec s;
  s.robots = {{1, 0, 0, 0}, {1, 3, 0, 0}};
  EXPECT_FALSE(s.problems().empty());
  EXPECT_THROW(SimbodyWorld w(s), std::invalid_argument);
  WorldSpec o;
  o.robots = {{1, 0, 0, 0}, {2, 0.3, 0, 0}};
  ASSERT_EQ(o.problems().size(), 1u);
  EXPECT_EQ(o.problems()[0].param, "robots");
  WorldSpec w;
  w.robots = {{1, 5.9, 0, 0}};
  w.walls = true;
  w.discs = {geom::Shape::disc(0, 0, 0.3), geom::Shape::disc(2, 2, 0.3)};
  EXPECT_TRUE(w.problems().at(0).message.find("inside a wall") != std::string::npos)
      << w.problems()[0].message;
  w.robots = {{1, 2.2, 2, 0}};
  EXPECT_TRUE(w.problems().at(0).message.find("obstacle disc 1") != std::string::npos)
      << w.problems()[0].message;
}

}  // namespace
}  // namespace cohort::plant
