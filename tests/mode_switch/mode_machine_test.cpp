// The mode state machine driven directly: timing of every switch, hysteresis, leader take-over.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "components/mode_switch/mode_machine.h"

using namespace cohort::modes;

namespace {

constexpr double kPeriod = 0.01;

// Drives one machine at 100 Hz, logging every transition with its time. Each step is given a
// target estimate (estimate() below) and a team (team_at(): robot `silent` stops publishing at
// `silent_at`).
struct Drive {
  ModeConfig config;
  ModeState state;
  double t = 0;
  std::vector<std::pair<double, Transition>> log;

  void step(const TargetView* target, const std::vector<MemberView>* team) {
    const Transition tr = update(state, config, t, kPeriod, target, team);
    if (tr.changed) log.push_back({t, tr});
    t = std::round((t + kPeriod) * 1e6) / 1e6;
  }
};

std::vector<MemberView> team_at(double t, std::int32_t silent = 0, double silent_at = 1e9,
                                bool drop_silent = false) {
  std::vector<MemberView> team;
  for (std::int32_t id = 1; id <= 3; ++id) {
    if (id == silent && t >= silent_at) {
      if (drop_silent) continue;
      team.push_back({id, silent_at - kPeriod});  // its last stamp, repeated
    } else {
      team.push_back({id, t});
    }
  }
  return team;
}

// An estimator that saw the target up to `last` (visible while within 0.2 s of a sighting).
TargetView estimate(double t, double first, double last) {
  TargetView v;
  if (t < first) return v;
  v.seen_at = std::min(t, last);
  v.visible = t - v.seen_at < 0.2;
  return v;
}

}  // namespace

TEST(ModeMachine, LeavesTrackTLostAfterTheLastSighting) {
  Drive d;
  d.config.id = 1;
  d.config.leader = 2;
  while (d.t < 5) {
    const TargetView v = estimate(d.t, 0.0, 2.0);
    const auto team = team_at(d.t);
    d.step(&v, &team);
  }
  ASSERT_EQ(d.log.size(), 1u);
  const auto& [when, tr] = d.log[0];
  EXPECT_EQ(tr.from, Mode::Track);
  EXPECT_EQ(tr.to, Mode::Follow);
  EXPECT_EQ(tr.leader, 2);
  EXPECT_STREQ(tr.reason, "target lost");
  EXPECT_GE(when, 2.0 + 1.0 - 1e-9);
  EXPECT_LT(when, 2.0 + 1.0 + kPeriod);
}

TEST(ModeMachine, ReturnsToTrackAfterTFoundOfVisibility) {
  Drive d;
  d.config.initial = Mode::Follow;
  d.config.t_found = 0.5;
  while (d.t < 8) {
    const TargetView v = estimate(d.t, 5.0, 1e9);  // seen continuously from t = 5
    const auto team = team_at(d.t);
    d.step(&v, &team);
  }
  ASSERT_EQ(d.log.size(), 1u);
  EXPECT_EQ(d.log[0].second.to, Mode::Track);
  EXPECT_STREQ(d.log[0].second.reason, "target found");
  EXPECT_GE(d.log[0].first, 5.5 - 1e-9);
  EXPECT_LT(d.log[0].first, 5.5 + kPeriod);
}

TEST(ModeMachine, FlickeringSightingsNeitherLoseNorFindTheTarget) {
  // Seen for 0.2 s, unseen for 0.4 s, repeatedly: the estimate is visible for at most 0.4 s at a
  // time (shorter than t_found) and never unseen for t_lost.
  for (Mode start : {Mode::Track, Mode::Follow}) {
    Drive d;
    d.config.initial = start;
    while (d.t < 10) {
      const double phase = std::fmod(d.t, 0.6);
      const double last = d.t - std::max(0.0, phase - 0.2);
      TargetView v;
      v.seen_at = last;
      v.visible = d.t - last < 0.2;
      const auto team = team_at(d.t);
      d.step(&v, &team);
    }
    EXPECT_TRUE(d.log.empty()) << to_string(start) << " switched at " << d.log[0].first;
  }
}

TEST(ModeMachine, AStaleVisibleEstimateIsLostAndNotFoundAgain) {
  Drive d;
  TargetView frozen;
  frozen.visible = true;
  frozen.seen_at = 1.0;  // the estimator stopped at t = 1 with the target in view
  while (d.t < 5) {
    const TargetView v = d.t < 1.0 ? estimate(d.t, 0, 1e9) : frozen;
    d.step(&v, nullptr);
  }
  ASSERT_EQ(d.log.size(), 1u);
  EXPECT_EQ(d.log[0].second.to, Mode::Follow);
  EXPECT_NEAR(d.log[0].first, 2.0, kPeriod);
}

TEST(ModeMachine, NoTargetEverLeavesTrackAfterTLost) {
  Drive d;
  while (d.t < 3) d.step(nullptr, nullptr);
  ASSERT_EQ(d.log.size(), 1u);
  EXPECT_STREQ(d.log[0].second.reason, "no target");
  EXPECT_NEAR(d.log[0].first, 1.0, 1e-9);
}

TEST(ModeMachine, SilentLeaderIsReplacedByTheLowestLiveId) {
  for (bool drop : {false, true}) {  // stale entry repeated, or missing from the message
    Drive d;
    d.config.id = 3;
    d.config.leader = 1;
    d.config.initial = Mode::Follow;
    d.config.t_leader = 0.5;
    while (d.t < 6) {
      const auto team = team_at(d.t, 1, 3.0, drop);
      d.step(nullptr, &team);
    }
    ASSERT_EQ(d.log.size(), 1u) << drop;
    const auto& [when, tr] = d.log[0];
    EXPECT_EQ(tr.from, Mode::Follow);
    EXPECT_EQ(tr.to, Mode::Follow);
    EXPECT_EQ(tr.leader, 2);
    EXPECT_STREQ(tr.reason, "leader silent");
    // Its last stamp is 2.99: replaced within t_leader plus one period of it.
    EXPECT_GE(when, 2.99 + 0.5 - 1e-9);
    EXPECT_LE(when, 2.99 + 0.5 + kPeriod + 1e-9);
  }
}

TEST(ModeMachine, ReturningLeaderLeadsAgainAfterTLeaderOfLife) {
  Drive d;
  d.config.id = 2;
  d.config.leader = 1;
  while (d.t < 8) {
    std::vector<MemberView> team = team_at(d.t);
    if (d.t >= 2.0 && d.t < 4.0) team[0].stamp = 1.99;  // robot 1 silent on [2, 4)
    d.step(nullptr, &team);
  }
  ASSERT_EQ(d.log.size(), 3u);  // no target (t = 1), leader silent, leader back
  EXPECT_EQ(d.log[1].second.leader, 2);
  EXPECT_STREQ(d.log[2].second.reason, "leader back");
  EXPECT_EQ(d.log[2].second.leader, 1);
  EXPECT_GE(d.log[2].first, 4.0 + 0.5 - 1e-9);
  EXPECT_LT(d.log[2].first, 4.0 + 0.5 + 2 * kPeriod);
}

TEST(ModeMachine, ThisRobotLeadsWhenItIsTheLowestLive) {
  Drive d;
  d.config.id = 2;
  d.config.leader = 3;
  while (d.t < 3) {
    std::vector<MemberView> team{{2, d.t}};  // 1 and 3 never appear
    d.step(nullptr, &team);
  }
  EXPECT_EQ(d.state.leader, 2);
  EXPECT_FALSE(is_live(d.state, d.config, 3, d.t));
  EXPECT_TRUE(is_live(d.state, d.config, 2, d.t));
}

TEST(ModeMachine, RobotsOnTheSameDataAgreeAtEveryStep) {
  // Robots 2 and 3 see the same estimate and team; robot 1, the preferred leader, dies at t = 4.
  Drive d[2];
  for (int i = 0; i < 2; ++i) {
    d[i].config.id = i + 2;
    d[i].config.leader = 1;
  }
  for (int k = 0; k < 1200; ++k) {
    const double t = d[0].t;
    const TargetView v = estimate(t, 0.0, t < 2 ? 1e9 : (t < 6 ? 2.0 : 1e9));  // unseen on [2, 6)
    const auto team = team_at(t, 1, 4.0);
    for (auto& x : d) x.step(&v, &team);
    ASSERT_EQ(d[1].state.mode, d[0].state.mode) << "t = " << t;
    ASSERT_EQ(d[1].state.leader, d[0].state.leader) << "t = " << t;
  }
  EXPECT_EQ(d[0].state.mode, Mode::Track);
  EXPECT_EQ(d[0].state.leader, 2);
  ASSERT_EQ(d[0].log.size(), 3u);
  EXPECT_EQ(std::string(d[0].log[0].second.reason), "target lost");
  EXPECT_EQ(d[0].log[0].second.leader, 1);
  EXPECT_EQ(std::string(d[0].log[1].second.reason), "leader silent");
  EXPECT_EQ(std::string(d[0].log[2].second.reason), "target found");
}
