// The nmpfc component through the Harness: its interface, the leader protocol, and bad inputs
// (safe braking command, a counted warning, never NaN, never over the limits).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "components/nmpfc/nmpfc_component.h"
#include "framework/core/registry.h"
#include "framework/core/testing.h"

namespace cohort {
void register_nmpfc(Registry& r);
}

using namespace cohort;
using cohort::nmpfc::NmpfcComponent;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

msgs::RobotState robot(int id, double x, double y, double theta, double vx = 0, double vy = 0) {
  msgs::RobotState r;
  r.id = id;
  r.pose = {x, y, theta};
  r.velocity = {vx, vy, 0};
  return r;
}

msgs::TeamStates team3() {
  msgs::TeamStates t;
  t.robots.push_back(robot(1, 3.5, -1.8, 0));
  t.robots.push_back(robot(2, -3.5, -1.8, 0));
  t.robots.push_back(robot(3, 0, 3.5, 0));
  return t;
}

msgs::TargetEstimate ball(double x = 0, double y = 0) {
  msgs::TargetEstimate e;
  e.visible = true;
  e.position = {x, y};
  return e;
}

Harness make(std::int64_t id = 1) {
  return Harness::of<NmpfcComponent>({{"id", id}});
}

// Speed, turn rate and their changes against the previous command, with the default limits.
void expect_safe(const msgs::BodyVelocity& c, const msgs::BodyVelocity& before, double dt = 0.1) {
  ASSERT_TRUE(std::isfinite(c.v) && std::isfinite(c.vn) && std::isfinite(c.w));
  EXPECT_LE(std::hypot(c.v, c.vn), 1.5 + 1e-9);
  EXPECT_LE(std::fabs(c.w), 3.0 + 1e-9);
  EXPECT_LE(std::hypot(c.v - before.v, c.vn - before.vn), 2.0 * dt + 1e-9);
  EXPECT_LE(std::fabs(c.w - before.w), 12.0 * dt + 1e-9);
}

}  // namespace

TEST(NmpfcComponent, DeclaresTheAgreedInterface) {
  Harness h = make();
  const ComponentSchema& s = h.schema();
  ASSERT_TRUE(s.input("team") && s.input("target") && s.input("mode") && s.input("obstacles"));
  EXPECT_EQ(s.input("team")->need, Need::Required);
  EXPECT_EQ(s.input("target")->need, Need::Optional);
  EXPECT_EQ(s.input("mode")->need, Need::Optional);
  EXPECT_EQ(s.input("obstacles")->need, Need::Optional);
  ASSERT_TRUE(s.output("cmd") && s.output("plan"));
  EXPECT_TRUE(s.feedthrough);
  EXPECT_EQ(s.rate_hz, 10);
  for (const char* p :
       {"id",         "p_val",    "p_val_follow", "d_val",    "d_m",      "d_o", "lambda_a", "lambda_0",
        "lambda_1",   "lambda_2", "lambda_3",     "lambda_4", "lambda_5", "n1",  "np",       "nc",
        "iterations", "v_max",    "a_max",        "w_max",    "k1",       "k2",  "T"})
    EXPECT_TRUE(s.param(p)) << p;
  EXPECT_TRUE(s.param("id")->required());
  EXPECT_THROW(Harness::of<NmpfcComponent>({{"id", std::int64_t{1}}, {"np", std::int64_t{8}}}),
               std::invalid_argument);
  EXPECT_THROW(Harness::of<NmpfcComponent>(
                   {{"id", std::int64_t{1}}, {"n1", std::int64_t{5}}, {"np", std::int64_t{3}}}),
               std::invalid_argument);
}

TEST(NmpfcComponent, IsRegisteredAsNmpfc) {
  Registry r;
  register_nmpfc(r);
  ASSERT_TRUE(r.has("nmpfc"));
  EXPECT_TRUE(r.schema("nmpfc").param("lambda_a"));
  const Instance i = r.make("nmpfc", {{"id", std::int64_t{3}}, {"p_val", std::int64_t{1}}, {"v_max", 0.7}});
  EXPECT_TRUE(i.problems.empty());
}

TEST(NmpfcComponent, DrivesTowardsTheTargetAndReportsItsPlan) {
  Harness h = make(1);
  h.set("team", team3());
  h.set("target", ball());
  h.step(0.0);
  const auto* cmd = h.out<msgs::BodyVelocity>("cmd");
  ASSERT_TRUE(cmd);
  EXPECT_EQ(cmd->id, 1);
  expect_safe(*cmd, msgs::BodyVelocity{});
  // Robot 1 at (3.5, -1.8) heading +x: the target is behind-left, it turns counter-clockwise.
  EXPECT_GT(cmd->w, 0);
  const auto* plan = h.out<msgs::NmpfcPlan>("plan");
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->status, msgs::NmpfcStatus::Solved);
  EXPECT_EQ(plan->robot_id, 1);
  EXPECT_EQ(plan->trajectory.size(), 8u);
  EXPECT_EQ(plan->controls.size(), 2u);
  EXPECT_EQ(plan->trajectory[0].x, 3.5);
  EXPECT_GT(plan->terms.distance, 0);
  EXPECT_GT(plan->terms.covariance, 0);
  EXPECT_NEAR(plan->terms.total,
              plan->terms.covariance + plan->terms.distance + plan->terms.facing + plan->terms.position +
                  plan->terms.mates + plan->terms.obstacles + plan->terms.effort + plan->terms.rest,
              1e-9);
  EXPECT_LE(plan->terms.total, plan->cost_start);
  EXPECT_GT(plan->iterations, 0);
  EXPECT_EQ(plan->warnings, 0u);
}

TEST(NmpfcComponent, ClosesTheLoopOnAnIdealRobot) {
  Harness h = make(2);
  msgs::TeamStates t = team3();
  h.set("target", ball());
  msgs::BodyVelocity before{};
  for (int k = 0; k < 80; ++k) {
    h.set("team", t);
    h.step();
    const msgs::BodyVelocity c = *h.out<msgs::BodyVelocity>("cmd");
    expect_safe(c, before);
    before = c;
    msgs::RobotState& me = t.robots[1];
    me.pose.theta += 0.1 * c.w;
    const double vx = std::cos(me.pose.theta) * c.v - std::sin(me.pose.theta) * c.vn;
    const double vy = std::sin(me.pose.theta) * c.v + std::cos(me.pose.theta) * c.vn;
    me.pose.x += 0.1 * vx;
    me.pose.y += 0.1 * vy;
    me.velocity = {vx, vy, c.w};
  }
  const msgs::RobotState& me = t.robots[1];
  EXPECT_NEAR(std::hypot(me.pose.x, me.pose.y), 1.2, 0.05);
  EXPECT_LE(std::fabs(nmpfc::angle_diff(me.pose.theta, std::atan2(-me.pose.y, -me.pose.x))),
            5 * nmpfc::kPi / 180);
}

TEST(NmpfcComponent, TheLeaderPublishesNoCommandInFollowMode) {
  Harness h = make(2);
  h.set("team", team3());
  h.set("target", ball());
  msgs::Mode m;
  m.robot_id = 2;
  m.formation = msgs::FormationMode::Follow;
  m.leader_id = 2;
  h.set("mode", m);
  h.run(3);
  EXPECT_EQ(h.writes("cmd"), 0u);
  ASSERT_TRUE(h.out<msgs::NmpfcPlan>("plan"));
  EXPECT_EQ(h.out<msgs::NmpfcPlan>("plan")->status, msgs::NmpfcStatus::Leader);
  // Even without states the leader stays silent: its path follower owns the robot.
  h.clear("team");
  h.step();
  EXPECT_EQ(h.writes("cmd"), 0u);
  // Another robot leads: this one follows it with cost (19), and drives.
  h.set("team", team3());
  m.leader_id = 3;
  h.set("mode", m);
  h.step();
  EXPECT_EQ(h.writes("cmd"), 1u);
  const auto* plan = h.out<msgs::NmpfcPlan>("plan");
  EXPECT_EQ(plan->status, msgs::NmpfcStatus::Solved);
  EXPECT_EQ(plan->mode, msgs::FormationMode::Follow);
  EXPECT_EQ(plan->leader_id, 3);
  EXPECT_EQ(plan->terms.covariance, 0);
  // Back to tracking: a command every step.
  m.formation = msgs::FormationMode::Track;
  h.set("mode", m);
  h.run(2);
  EXPECT_EQ(h.writes("cmd"), 3u);
}

namespace {

// Steps the component to speed on good inputs, then once on bad ones; checks the stop.
void expect_stop(const std::function<void(Harness&)>& spoil, const char* warning, std::uint32_t bit,
                 std::int64_t id = 1) {
  Harness h = make(id);
  h.set("team", team3());
  h.set("target", ball());
  h.run(8);
  const msgs::BodyVelocity moving = *h.out<msgs::BodyVelocity>("cmd");
  EXPECT_GT(std::hypot(moving.v, moving.vn), 0.5) << warning;
  spoil(h);
  h.step();
  const auto* cmd = h.out<msgs::BodyVelocity>("cmd");
  ASSERT_TRUE(cmd) << warning;
  EXPECT_EQ(cmd->id, id);
  expect_safe(*cmd, moving);
  EXPECT_LT(std::hypot(cmd->v, cmd->vn), std::hypot(moving.v, moving.vn)) << warning << ": brakes";
  EXPECT_EQ(h.warnings(warning), 1u) << warning;
  const auto* plan = h.out<msgs::NmpfcPlan>("plan");
  EXPECT_EQ(plan->status, msgs::NmpfcStatus::Stopped) << warning;
  EXPECT_TRUE(plan->warnings & bit) << warning;
  // It keeps braking, every step, down to rest.
  msgs::BodyVelocity before = *cmd;
  for (int k = 0; k < 15; ++k) {
    h.step();
    const msgs::BodyVelocity c = *h.out<msgs::BodyVelocity>("cmd");
    expect_safe(c, before);
    before = c;
  }
  EXPECT_EQ(std::hypot(before.v, before.vn), 0) << warning;
  EXPECT_EQ(h.warnings(warning), 16u);
}

}  // namespace

TEST(NmpfcComponent, BadInputsStopSafelyWithACountedWarning) {
  expect_stop([](Harness& h) { h.set("team", msgs::TeamStates{}); }, "nmpfc: own id missing from the team",
              msgs::kNmpfcOwnMissing);
  expect_stop([](Harness& h) { h.clear("team"); }, "nmpfc: no team states", msgs::kNmpfcNoTeam);
  expect_stop(
      [](Harness& h) {
        msgs::TeamStates t = team3();
        t.robots[0].pose.x = kNaN;
        h.set("team", t);
      },
      "nmpfc: own state not finite", msgs::kNmpfcOwnNotFinite);
  expect_stop(
      [](Harness& h) {
        msgs::TeamStates t = team3();
        t.robots[0].velocity.vy = kInf;
        h.set("team", t);
      },
      "nmpfc: own state not finite", msgs::kNmpfcOwnNotFinite);
  expect_stop([](Harness& h) { h.clear("target"); }, "nmpfc: no target estimate", msgs::kNmpfcNoTarget);
  expect_stop([](Harness& h) { h.set("target", ball(kNaN, 0)); }, "nmpfc: target estimate not finite",
              msgs::kNmpfcTargetNotFinite);
  expect_stop(
      [](Harness& h) {
        msgs::TargetEstimate e = ball();
        e.velocity.x = -kInf;
        h.set("target", e);
      },
      "nmpfc: target estimate not finite", msgs::kNmpfcTargetNotFinite);
  expect_stop(
      [](Harness& h) {
        // The robot reached the ball's reported position exactly.
        msgs::TeamStates t = team3();
        h.set("target", ball(t.robots[0].pose.x, t.robots[0].pose.y));
      },
      "nmpfc: target at zero distance", msgs::kNmpfcTargetAtRobot);
  expect_stop(
      [](Harness& h) {
        msgs::Mode m;
        m.formation = msgs::FormationMode::Follow;
        m.leader_id = 7;  // not in the team
        h.set("mode", m);
      },
      "nmpfc: leader missing from the team", msgs::kNmpfcLeaderMissing);
  expect_stop(
      [](Harness& h) {
        msgs::TeamStates t = team3();
        t.robots[2].pose.theta = kNaN;
        h.set("team", t);
        msgs::Mode m;
        m.formation = msgs::FormationMode::Follow;
        m.leader_id = 3;
        h.set("mode", m);
      },
      "nmpfc: leader state not finite", msgs::kNmpfcLeaderNotFinite);
  expect_stop(
      [](Harness& h) {
        msgs::TeamStates t = team3();
        t.robots[1].pose.y = kNaN;
        h.set("team", t);
      },
      "nmpfc: mate state not finite", msgs::kNmpfcMateNotFinite);
  expect_stop(
      [](Harness& h) {
        msgs::TeamStates t = team3();
        t.robots[2].velocity.vx = kInf;
        h.set("team", t);
      },
      "nmpfc: mate state not finite", msgs::kNmpfcMateNotFinite);
}

// An obstacle that cannot be placed is left out with a counted warning, the rule of every family
// that reads obstacles: the step solves exactly as without it, and its plan carries the bit.
TEST(NmpfcComponent, ABadObstacleIsLeftOutWithACountedWarning) {
  const char* what = "nmpfc: an obstacle with a non-finite value or a negative size was ignored";
  msgs::Obstacles good;
  good.discs.push_back(msgs::Disc{{2.5, -1.0}, 0.3});
  Harness clean = make(1);
  clean.set("team", team3());
  clean.set("target", ball());
  clean.set("obstacles", good);
  clean.step(0.0);
  const msgs::NmpfcPlan expected = *clean.out<msgs::NmpfcPlan>("plan");
  for (const msgs::Disc& bad :
       {msgs::Disc{{kNaN, 0}, 0.3}, msgs::Disc{{1, 1}, kInf}, msgs::Disc{{1, 1}, -1}}) {
    Harness h = make(1);
    h.set("team", team3());
    h.set("target", ball());
    msgs::Obstacles obs = good;
    obs.discs.push_back(bad);
    h.set("obstacles", obs);
    h.step(0.0);
    const auto* plan = h.out<msgs::NmpfcPlan>("plan");
    ASSERT_TRUE(plan);
    EXPECT_EQ(plan->status, msgs::NmpfcStatus::Solved);
    EXPECT_EQ(plan->warnings, std::uint32_t{msgs::kNmpfcObstacleNotFinite});
    EXPECT_EQ(h.warnings(what), 1u);
    const auto* cmd = h.out<msgs::BodyVelocity>("cmd");
    ASSERT_TRUE(cmd);
    EXPECT_EQ(cmd->v, expected.command.v);
    EXPECT_EQ(cmd->vn, expected.command.vn);
    EXPECT_EQ(cmd->w, expected.command.w);
    EXPECT_EQ(plan->trajectory, expected.trajectory);
    EXPECT_EQ(plan->terms.obstacles, expected.terms.obstacles);

    h.set("obstacles", good);
    h.step();
    EXPECT_EQ(h.out<msgs::NmpfcPlan>("plan")->warnings, 0u) << "good input sets no bit";
    EXPECT_EQ(h.warnings(what), 1u) << "good input counts no further warning";
  }
}

TEST(NmpfcComponent, NoInputsAtAllGiveAStopFromRest) {
  Harness h = make(1);
  h.step(0.0);
  const auto* cmd = h.out<msgs::BodyVelocity>("cmd");
  ASSERT_TRUE(cmd);
  EXPECT_EQ(cmd->v, 0);
  EXPECT_EQ(cmd->vn, 0);
  EXPECT_EQ(cmd->w, 0);
  EXPECT_EQ(h.warnings("nmpfc: no team states"), 1u);
}

TEST(NmpfcComponent, AnObstacleCounts) {
  Harness h = make(1);
  h.set("team", team3());
  h.set("target", ball());
  msgs::Obstacles obs;
  obs.discs.push_back(msgs::Disc{{2.5, -1.0}, 0.3});
  h.set("obstacles", obs);
  h.step(0.0);
  const auto* plan = h.out<msgs::NmpfcPlan>("plan");
  EXPECT_EQ(plan->status, msgs::NmpfcStatus::Solved);
  EXPECT_GT(plan->terms.obstacles, 0);
  expect_safe(*h.out<msgs::BodyVelocity>("cmd"), msgs::BodyVelocity{});
}

TEST(NmpfcComponent, RealRobotLimits) {
  Harness h = Harness::of<NmpfcComponent>(
      {{"id", std::int64_t{1}}, {"v_max", 0.7}, {"iterations", std::int64_t{20}}});
  h.set("team", team3());
  h.set("target", ball());
  double fastest = 0;
  for (int k = 0; k < 30; ++k) {
    h.step();
    const auto* c = h.out<msgs::BodyVelocity>("cmd");
    fastest = std::max(fastest, std::hypot(c->v, c->vn));
    EXPECT_LE(h.out<msgs::NmpfcPlan>("plan")->iterations, 20);
  }
  EXPECT_LE(fastest, 0.7 + 1e-12);
  EXPECT_GT(fastest, 0.69);
}
