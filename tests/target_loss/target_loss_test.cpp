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

#include "tests/target_loss/scenario_checks.h"

namespace cohort::target_loss_test {

using msgs::FormationMode;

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

TEST(TargetLoss, SameSeedSameSearchOtherSeedsOtherPaths) {
  const ScenarioRun a = run_graph({"graphs/target_loss/ball_occluded.yaml"});
  const ScenarioRun b = run_graph({"graphs/target_loss/ball_occluded.yaml"});
  ASSERT_FALSE(a.paths.empty());
  EXPECT_EQ(a.paths, b.paths);  // every planned path, to the last bit
  ASSERT_EQ(a.switches.size(), b.switches.size());
  for (std::size_t i = 0; i < a.switches.size(); ++i) EXPECT_EQ(a.switches[i].t, b.switches[i].t);
  // The planner draws from the graph seed: other seeds plan other detours, with the same outcome.
  for (std::uint64_t seed : {2u, 3u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    RunSpec spec{"graphs/target_loss/ball_occluded.yaml"};
    spec.seed = seed;
    const ScenarioRun c = run_graph(spec);
    EXPECT_NE(c.paths, a.paths);
    const double lost = expect_search_on_time(c, 6.0, 1);
    const double found = found_at(c, lost);
    ASSERT_GT(found, lost);
    EXPECT_LE(found - lost, search_bound());
    expect_converged(c);
    expect_no_collision(c);
  }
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
