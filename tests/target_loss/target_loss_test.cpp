// The target-loss scenarios of issue 5 in closed loop (plant, cameras, estimators, NMPFCs, mode
// switches, search planners and path followers from the graph files), judged on the run:
//   - the switch to search comes t_lost after the last sighting, within one mode-switch period,
//     and the whole team switches together, to one leader;
//   - on straight stretches of the search the followers keep D_val +- 0.3 m from the leader and
//     the inner product of (19c) within 0.3 of -P_val;
//   - the search finds the ball within a bound derived from the area and the leader's speed;
//   - the team switches back and converges as in Sim 1 (D_val +- 0.1 m, facing within 5 degrees,
//     spread at least 90 degrees apart);
//   - no collision at all (robots, obstacles, walls, ball);
//   - a silent leader is replaced within t_leader plus one period.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "components/leader_planner/search_pattern.h"
#include "tests/target_loss/target_loss_run.h"

namespace cohort::target_loss_test {
namespace {

using msgs::FormationMode;

// The settings of graphs/target_loss/team3_search.yaml and search_robot.yaml.
constexpr double kTLost = 1.0, kTFound = 0.5, kTLeader = 0.5;
constexpr double kDVal = 1.2, kLeaderSpeed = 1.0;
const double kDeg = std::acos(-1.0) / 180;
// A follower is judged once the leader has gone straight this long [s]: after a quarter turn the
// follower beside the leader needs about 5 s to come round (the paper's "jumps" at each turn).
constexpr double kSettle = 5.0;

// P_val of (19c) per robot in the target-loss team: 2 behind the leader, 3 beside it (1 leads).
double p_val_follow(std::int32_t id) {
  return id == 3 ? 0.0 : 1.0;
}

/// How long a search may take, from the area and the leader's speed: every point of the field is
/// within a camera's range (3 m) of the lawnmower (lanes 2.2 m apart, 1.8 m from the edges), so one
/// whole pass sees all of it. A ball placed just behind the leader waits for the next pass: the
/// leader first reaches its pattern (at most the inset area's diagonal), ends the pass it is on and
/// makes one more, each at most the longer of the two lane directions. A quarter more for turns
/// and detours, and t_found to be sure.
double search_bound() {
  planner::LawnmowerSpec along;
  along.area = {{-6, -4}, {6, 4}};
  along.margin = {1.8, 1.8};
  along.spacing = 3.0;
  planner::LawnmowerSpec across = along;
  across.along_longer = false;
  const double pass = std::max(planner::lawnmower_length(along), planner::lawnmower_length(across));
  const double reach = std::hypot(12 - 2 * 1.8, 8 - 2 * 1.8);
  return kTFound + 1.25 * (reach + 2 * pass) / kLeaderSpeed;
}

void expect_no_collision(const ScenarioRun& run) {
  EXPECT_EQ(run.collisions_total, 0u);
  for (const auto& c : run.contacts) ADD_FAILURE() << "contact " << c.a << " / " << c.b << " at t = " << c.t;
}

/// The team leaves Track t_lost after the last sighting (within one mode-switch period), all
/// together, to the same leader. Returns the time of the switch.
double expect_search_on_time(const ScenarioRun& run, double after, std::int32_t leader) {
  double when = -1;
  for (std::int32_t id = 1; id <= 3; ++id) {
    const Switch* sw = nullptr;
    for (const auto& s : run.switches)
      if (s.robot == id && s.t >= after && s.from == FormationMode::Track && s.to == FormationMode::Follow) {
        sw = &s;
        break;
      }
    if (!sw) {
      ADD_FAILURE() << "robot " << id << " never switched to search after t = " << after;
      continue;
    }
    EXPECT_EQ(sw->reason, "target lost");
    EXPECT_EQ(sw->leader, leader);
    const auto seen = last_sighting(run, sw->t);
    if (!seen) {
      ADD_FAILURE() << "no sighting before the switch";
      continue;
    }
    EXPECT_GE(sw->t - *seen, kTLost - 1e-9) << "robot " << id << " left Track early";
    EXPECT_LE(sw->t - *seen, kTLost + run.mode_period + 1e-9)
        << "robot " << id << " switched " << sw->t - *seen << " s after the last sighting";
    if (when >= 0) {
      EXPECT_LE(std::fabs(sw->t - when), run.mode_period + 1e-9) << "the team did not switch together";
    }
    when = sw->t;
  }
  return when;
}

/// The first return to Track after `after`, all robots within one period of each other; -1 if none.
double found_at(const ScenarioRun& run, double after) {
  double when = -1;
  for (std::int32_t id = 1; id <= 3; ++id) {
    for (const auto& s : run.switches)
      if (s.robot == id && s.t >= after && s.to == FormationMode::Track) {
        EXPECT_EQ(s.reason, "target found");
        if (when >= 0) {
          EXPECT_LE(std::fabs(s.t - when), run.mode_period + 1e-9);
        }
        when = s.t;
        break;
      }
  }
  return when;
}

/// Followers on straight stretches of the leader in [from, to]: D_val +- 0.3 m, inner product of
/// (19c) within 0.3 of -P_val. Returns the number of samples judged.
int expect_formation(const ScenarioRun& run, std::int32_t leader, const std::vector<std::int32_t>& followers,
                     double from, double to) {
  const auto straight = straight_stretches(run, leader, from, to, kSettle);
  for (const Sample* s : straight) {
    const msgs::RobotState* l = s->find(leader);
    for (std::int32_t f : followers) {
      const msgs::RobotState* r = s->find(f);
      if (!r) {
        ADD_FAILURE() << "robot " << f << " missing at t = " << s->t;
        continue;
      }
      EXPECT_NEAR(distance(*r, *l), kDVal, 0.3) << "robot " << f << " at t = " << s->t;
      EXPECT_NEAR(follow_inner_product(*r, *l), -p_val_follow(f), 0.3) << "robot " << f << " at t = " << s->t;
    }
  }
  return static_cast<int>(straight.size());
}

/// The end of the run as Sim 1 ends: every robot D_val +- 0.1 m from the ball, facing it within
/// 5 degrees, the three spread at least 90 degrees apart around it.
void expect_converged(const ScenarioRun& run) {
  ASSERT_FALSE(run.samples.empty());
  const Sample& last = run.samples.back();
  ASSERT_TRUE(last.ball.present);
  const metrics::Point ball{last.ball.position.x, last.ball.position.y};
  std::vector<metrics::Pose> poses;
  for (const auto& r : last.robots) {
    const metrics::Pose p{r.pose.x, r.pose.y, r.pose.theta};
    poses.push_back(p);
    EXPECT_NEAR(metrics::distance(p, ball), kDVal, 0.1) << "robot " << r.id;
    EXPECT_LE(std::fabs(metrics::facing_error(p, ball)), 5 * kDeg) << "robot " << r.id;
  }
  EXPECT_GE(metrics::smallest_gap(poses, ball), 90 * kDeg);
}

void report(const char* name, const ScenarioRun& run, double lost, double found, int straight) {
  std::printf(
      "[%s] %.0f s in %.2f s wall: lost at %.2f s, found at %.2f s (bound %.1f s), %d straight samples\n",
      name, run.sim_s, run.wall_s, lost, found, search_bound(), straight);
}

}  // namespace

TEST(TargetLoss, BallRemovedAndReinserted) {
  const ScenarioRun run = run_graph({"graphs/target_loss/ball_removed.yaml"});
  ASSERT_FALSE(run.samples.empty());
  EXPECT_TRUE(run.switches.size() >= 6u);
  const double lost = expect_search_on_time(run, 8.0, 1);  // removed at 8 s
  const double found = found_at(run, lost);
  ASSERT_GT(found, 12.0) << "found before the ball was put back at 12 s";
  EXPECT_LE(found - 12.0, search_bound());
  const int n = expect_formation(run, 1, {2, 3}, lost, found);
  EXPECT_GE(n, 20) << "no straight stretch to judge the formation on";
  expect_converged(run);
  expect_no_collision(run);
  report("ball_removed", run, lost, found, n);
}

TEST(TargetLoss, BallOccludedBehindABarrier) {
  const ScenarioRun run = run_graph({"graphs/target_loss/ball_occluded.yaml"});
  ASSERT_FALSE(run.samples.empty());
  const double lost = expect_search_on_time(run, 6.0, 1);  // kicked at 6 s
  const double found = found_at(run, lost);
  ASSERT_GT(found, lost);
  EXPECT_LE(found - lost, search_bound());
  // The search here is mostly detours around the barrier: whatever straight stretch it has is
  // judged, but there may be none long enough.
  const int n = expect_formation(run, 1, {2, 3}, lost, found);
  expect_converged(run);
  expect_no_collision(run);
  report("ball_occluded", run, lost, found, n);
}

TEST(TargetLoss, BallLeavesTheField) {
  const ScenarioRun run = run_graph({"graphs/target_loss/ball_leaves_field.yaml"});
  ASSERT_FALSE(run.samples.empty());
  const double lost = expect_search_on_time(run, 6.0, 1);  // kicked out at 6 s
  const double found = found_at(run, lost);
  ASSERT_GT(found, 20.0) << "found before the throw-in at 20 s";
  EXPECT_LE(found - 20.0, search_bound());
  // The search stays on the field, whatever was out there: the leader inside the area once it
  // has come back to its pattern (it starts from where it chased the ball).
  for (const auto& s : run.samples) {
    if (s.t < lost + 8.0 || s.t > found) continue;
    const msgs::RobotState* l = s.find(1);
    EXPECT_LE(std::fabs(l->pose.x), 6.0) << "t = " << s.t;
    EXPECT_LE(std::fabs(l->pose.y), 4.0) << "t = " << s.t;
  }
  const int n = expect_formation(run, 1, {2, 3}, lost, found);
  EXPECT_GE(n, 20);
  expect_converged(run);
  expect_no_collision(run);
  report("ball_leaves_field", run, lost, found, n);
}

TEST(TargetLoss, SilentLeaderIsReplaced) {
  RunSpec spec{"graphs/target_loss/leader_lost.yaml"};
  spec.heard_topic = "link.states";
  const ScenarioRun run = run_graph(spec);
  ASSERT_FALSE(run.samples.empty());
  ASSERT_TRUE(run.last_relayed.count(1));
  const double silent_from = run.last_relayed.at(1);  // robot 1's last stamp its mates heard
  EXPECT_NEAR(silent_from, 12.0, 0.011);
  for (std::int32_t id : {2, 3}) {
    const auto sw = switches_of(run, id);
    ASSERT_EQ(sw.size(), 1u) << "robot " << id;
    EXPECT_EQ(sw[0].reason, "leader silent");
    EXPECT_EQ(sw[0].leader, 2);  // the lowest live id
    EXPECT_EQ(sw[0].to, FormationMode::Follow);
    EXPECT_GE(sw[0].t - silent_from, kTLeader - 1e-9);
    EXPECT_LE(sw[0].t - silent_from, kTLeader + run.mode_period + 1e-9) << "robot " << id;
  }
  EXPECT_TRUE(switches_of(run, 1).empty());  // the silent robot never hears of it
  // Before: robots 2 and 3 follow robot 1; after: robot 3 follows robot 2.
  const int before = expect_formation(run, 1, {2, 3}, 0.0, silent_from);
  const double takeover = switches_of(run, 2)[0].t;
  const int after = expect_formation(run, 2, {3}, takeover, run.sim_s);
  EXPECT_GE(before, 20);
  EXPECT_GE(after, 20);
  // Robot 2 leads a search of its own: it publishes paths from the takeover on.
  bool leads = false;
  for (const auto& p : run.paths) leads = leads || p.rfind("planner_2.path", 0) == 0;
  EXPECT_TRUE(leads);
  expect_no_collision(run);
  std::printf("[leader_lost] silent from %.2f s, robot 2 leads from %.2f s; %d + %d straight samples\n",
              silent_from, takeover, before, after);
}

TEST(TargetLoss, DemoTellsTheWholeStory) {
  const ScenarioRun run = run_graph({"graphs/demo.yaml"});
  ASSERT_FALSE(run.samples.empty());
  const double lost = expect_search_on_time(run, 6.0, 1);
  const double found = found_at(run, lost);
  ASSERT_GT(found, lost);
  EXPECT_LE(found - lost, search_bound());
  expect_converged(run);
  expect_no_collision(run);
  report("demo", run, lost, found, 0);
}

TEST(TargetLoss, SameSeedSameSearch) {
  const ScenarioRun a = run_graph({"graphs/target_loss/ball_occluded.yaml"});
  const ScenarioRun b = run_graph({"graphs/target_loss/ball_occluded.yaml"});
  ASSERT_FALSE(a.paths.empty());
  EXPECT_EQ(a.paths, b.paths);  // every planned path, to the last bit
  ASSERT_EQ(a.switches.size(), b.switches.size());
  for (std::size_t i = 0; i < a.switches.size(); ++i) EXPECT_EQ(a.switches[i].t, b.switches[i].t);
}

TEST(PaperScenario, Sim3LeaderFollowing) {
  const ScenarioRun run = run_graph({"graphs/paper/sim3_leader_following.yaml"});
  ASSERT_FALSE(run.samples.empty());
  EXPECT_TRUE(run.switches.empty());  // no target: Follow all along, robot 2 leading
  // P_val = 1 for robot 1 (behind the leader), 0 for robot 3 (beside it), as the paper sets them.
  // Judged from t = 8 s: robot 3 starts 8.2 m from the leader and needs the first lane to join.
  const auto straight = straight_stretches(run, 2, 8.0, run.sim_s, kSettle);
  for (const Sample* s : straight) {
    const msgs::RobotState* l = s->find(2);
    for (std::int32_t f : {1, 3}) {
      const msgs::RobotState* r = s->find(f);
      EXPECT_NEAR(distance(*r, *l), kDVal, 0.3) << "robot " << f << " at t = " << s->t;
      EXPECT_NEAR(follow_inner_product(*r, *l), f == 1 ? -1.0 : 0.0, 0.3)
          << "robot " << f << " at t = " << s->t;
    }
  }
  EXPECT_GE(straight.size(), 30u);
  // The leader's three big turns, near where the paper reports them.
  for (const auto& corner : std::vector<std::pair<double, double>>{{-4.5, -3}, {-4.5, 3}, {4.5, 3}}) {
    double closest = 1e9;
    for (const auto& s : run.samples)
      closest =
          std::min(closest, std::hypot(s.find(2)->pose.x - corner.first, s.find(2)->pose.y - corner.second));
    EXPECT_LT(closest, 0.6) << "corner (" << corner.first << ", " << corner.second << ")";
  }
  expect_no_collision(run);
  std::printf("[sim3] %.0f s in %.2f s wall, %zu straight samples\n", run.sim_s, run.wall_s, straight.size());
}

}  // namespace cohort::target_loss_test
