// The mode_switch component through the Harness: message fields and event publishing.
#include <gtest/gtest.h>

#include "components/mode_switch/mode_switch.h"
#include "framework/core/testing.h"

using namespace cohort;

namespace {

msgs::TeamStates team_at(double t, bool with_leader = true) {
  msgs::TeamStates team;
  for (int id = 1; id <= 3; ++id) {
    if (id == 1 && !with_leader) continue;
    msgs::RobotState r;
    r.id = id;
    r.stamp = t;
    team.robots.push_back(r);
  }
  return team;
}

msgs::TargetEstimate seen(double t, double since_seen) {
  msgs::TargetEstimate e;
  e.robot_id = 2;
  e.visible = since_seen < 0.2;
  e.time_since_seen = since_seen;
  e.stamp = t;
  return e;
}

}  // namespace

TEST(ModeSwitchComponent, PublishesModeEveryStepAndEventsOnChange) {
  auto h = Harness::of<ModeSwitch>({{"id", std::int64_t{2}}, {"leader", std::int64_t{1}}});
  EXPECT_EQ(h.schema().rate_hz, 100);
  // Seen until t = 1.0, then not.
  for (int k = 0; k <= 250; ++k) {
    const double t = k * 0.01;
    h.set("team", team_at(t));
    h.set("target", seen(t, t <= 1.0 ? 0.0 : t - 1.0));
    h.step(t);
    const msgs::Mode* m = h.out<msgs::Mode>("mode");
    ASSERT_NE(m, nullptr);
    EXPECT_EQ(m->robot_id, 2);
    EXPECT_DOUBLE_EQ(m->stamp, t);
    EXPECT_EQ(m->formation, t < 2.0 - 1e-9 ? msgs::FormationMode::Track : msgs::FormationMode::Follow) << t;
  }
  EXPECT_EQ(h.writes("mode"), 251u);
  ASSERT_EQ(h.writes("switches"), 1u);
  const msgs::ModeSwitch* e = h.out<msgs::ModeSwitch>("switches");
  EXPECT_EQ(e->robot_id, 2);
  EXPECT_NEAR(e->time, 2.0, 1e-9);
  EXPECT_EQ(e->from, msgs::FormationMode::Track);
  EXPECT_EQ(e->to, msgs::FormationMode::Follow);
  EXPECT_EQ(e->leader_id, 1);
  EXPECT_EQ(e->reason.str(), "target lost");
}

TEST(ModeSwitchComponent, TakesOverWhenTheLeaderDisappears) {
  auto h = Harness::of<ModeSwitch>(
      {{"id", std::int64_t{3}}, {"leader", std::int64_t{1}}, {"initial", std::string("follow")}});
  for (int k = 0; k <= 200; ++k) {
    const double t = k * 0.01;
    h.set("team", team_at(t, t < 1.0));  // the leader's entry vanishes at t = 1
    h.step(t);
  }
  ASSERT_EQ(h.writes("switches"), 1u);
  const msgs::ModeSwitch* e = h.out<msgs::ModeSwitch>("switches");
  EXPECT_EQ(e->leader_id, 2);
  EXPECT_EQ(e->reason.str(), "leader silent");
  EXPECT_GE(e->time, 0.99 + 0.5 - 1e-9);
  EXPECT_LE(e->time, 0.99 + 0.5 + 0.01 + 1e-9);
  EXPECT_EQ(h.out<msgs::Mode>("mode")->leader_id, 2);
}

msgs::Observation beat(int id) {
  msgs::Observation o;
  o.robot_id = id;
  return o;
}

TEST(ModeSwitchComponent, AMateWhoseCameraFallsSilentIsDeadThoughItsStateGoesOn) {
  // The plant keeps publishing robot 1's state; robot 1's camera stops at t = 1 (its process
  // was killed): robot 3 takes robot 2 as leader t_leader later.
  auto h = Harness::of<ModeSwitch>(
      {{"id", std::int64_t{3}}, {"leader", std::int64_t{1}}, {"initial", std::string("follow")}});
  for (int k = 0; k <= 200; ++k) {
    const double t = k * 0.01;
    h.set("team", team_at(t));
    if (t < 1.0) h.set("mates", beat(1), 0);
    h.set("mates", beat(2), 1);
    h.step(t);
  }
  ASSERT_EQ(h.writes("switches"), 1u);
  const msgs::ModeSwitch* e = h.out<msgs::ModeSwitch>("switches");
  EXPECT_EQ(e->leader_id, 2);
  EXPECT_EQ(e->reason.str(), "leader silent");
  EXPECT_GE(e->time, 0.99 + 0.5 - 1e-9);
  EXPECT_LE(e->time, 0.99 + 0.5 + 0.01 + 1e-9);
}

TEST(ModeSwitchComponent, MatesThatKeepTalkingChangeNothing) {
  auto with = Harness::of<ModeSwitch>({{"id", std::int64_t{3}}, {"leader", std::int64_t{1}}});
  auto without = Harness::of<ModeSwitch>({{"id", std::int64_t{3}}, {"leader", std::int64_t{1}}});
  for (int k = 0; k <= 300; ++k) {
    const double t = k * 0.01;
    for (auto* h : {&with, &without}) {
      h->set("team", team_at(t, t < 1.0));
      h->set("target", seen(t, t <= 0.5 ? 0.0 : t - 0.5));
    }
    with.set("mates", beat(1), 0);
    with.set("mates", beat(2), 1);
    with.step(t);
    without.step(t);
    ASSERT_EQ(with.out<msgs::Mode>("mode")->leader_id, without.out<msgs::Mode>("mode")->leader_id) << t;
    ASSERT_EQ(with.out<msgs::Mode>("mode")->formation, without.out<msgs::Mode>("mode")->formation) << t;
  }
  EXPECT_EQ(with.writes("switches"), without.writes("switches"));
}

TEST(ModeSwitchComponent, RequiresIdAndLeader) {
  // Required parameters have no default: the schema says so (the loader rejects a graph without).
  auto h = Harness::of<ModeSwitch>({{"id", std::int64_t{1}}, {"leader", std::int64_t{1}}});
  EXPECT_TRUE(h.schema().param("id")->required());
  EXPECT_TRUE(h.schema().param("leader")->required());
  EXPECT_THROW(
      Harness::of<ModeSwitch>({{"id", std::int64_t{1}}, {"leader", std::int64_t{1}}, {"t_lost", -1.0}}),
      std::invalid_argument);
}
