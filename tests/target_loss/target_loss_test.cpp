// The target-loss scenarios in closed loop (plant, cameras, estimators, NMPFCs, mode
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

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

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

// Real 3 (section 3.2.3): leader 1 at 0.5 m/s, followers at up to 0.7 m/s, robot 2 ahead of the
// leader (P_val = -1), robot 3 beside it (P_val = 0). The leader's path is a loop of 90-degree
// right turns after an initial reversal (it joins the first lane at its far end).
//
// When the check starts after a turn, derived: before a 90-degree turn the followers hold their
// places (robot 2 ahead, robot 3 beside); after it robot 2 is beside the new heading and robot 3
// ahead of or behind it. The slowest of these is robot 3 from straight behind to |u.V~| <= 0.3
// (round_the_leader_time: 5.4 s at 0.2-0.49 m/s relative); robot 2 beside -> 0.7 takes 4.3 s.
// A sample is judged when the leader has gone straight that long: T_settle = 5.4 s.
//
// The first lane follows a reversal, out of which robot 2 comes 62 degrees off straight behind on
// the north, the side robot 3 comes in on and takes the beside place. (19c) is flat straight
// behind and (19d) holds robot 2 from passing robot 3; at best it needs 11.5 s of the lane's ~15 s
// from straight behind to u.V~ = 0.7. The way-round rule (components/nmpfc/side.h) commits it to
// the south, the way with no mate on it, and pushes it round: it is judged on the lane's last
// second, within 0.3 of ahead. Without the rule (lambda_side = 0) it stays straight behind
// (measured mean -0.98 over the lane). Robot 2 then enters the next two turns 35-40 degrees short
// of ahead, on the south (left) side, which a right turn takes to ~130 degrees round; it is back
// within 0.3 of ahead by the time the leader has gone straight T_settle after each.
TEST(PaperScenario, Real3LeaderFollowing) {
  const ScenarioRun run = run_graph({"graphs/paper/real3_leader_following.yaml"});
  ASSERT_FALSE(run.samples.empty());
  EXPECT_TRUE(run.switches.empty());  // no target: Follow all along, robot 1 leading
  constexpr double kLeader = 0.5, kFollower = 0.7;
  const double settle = std::max({round_the_leader_time(-1.0, -0.3, kLeader, kFollower, kDVal),
                                  round_the_leader_time(0.0, 0.7, kLeader, kFollower, kDVal),
                                  round_the_leader_time(1.0, 0.3, kLeader, kFollower, kDVal)});
  EXPECT_NEAR(settle, 5.40, 0.01);
  EXPECT_NEAR(round_the_leader_time(-1.0, 0.7, kLeader, kFollower, kDVal), 11.54, 0.01);
  // The first turn: the leader's heading leaves the first lane's (west) by more than 45 degrees.
  double first_turn = run.sim_s;
  for (const auto& s : run.samples) {
    const msgs::RobotState* l = s.find(1);
    if (s.t > 5.0 && std::hypot(l->velocity.vx, l->velocity.vy) > 0.3 &&
        l->velocity.vy > std::fabs(l->velocity.vx)) {
      first_turn = s.t;
      break;
    }
  }
  EXPECT_GT(first_turn, 15.0);
  const auto straight = straight_stretches(run, 1, 0.0, run.sim_s, settle, 5.0, 0.4);
  int judged2 = 0, judged3 = 0;
  double lane1_ip = 0, lane1_end = 0, lane1_ahead = -1;
  int lane1_n = 0;
  for (const Sample* s : straight) {
    const msgs::RobotState* l = s->find(1);
    for (std::int32_t f : {2, 3}) {
      const msgs::RobotState* r = s->find(f);
      EXPECT_NEAR(distance(*r, *l), kDVal, 0.3) << "robot " << f << " at t = " << s->t;
      const double ip = follow_inner_product(*r, *l);
      if (f == 2 && s->t < first_turn) {  // the first lane: judged on its last second below
        lane1_ip += ip;
        ++lane1_n;
        lane1_end = s->t;
        if (lane1_ahead < 0 && ip >= 0.7) lane1_ahead = s->t;
        continue;
      }
      EXPECT_NEAR(ip, f == 2 ? 1.0 : 0.0, 0.3) << "robot " << f << " at t = " << s->t;
      ++(f == 2 ? judged2 : judged3);
    }
  }
  int lane1_last = 0;
  for (const Sample* s : straight) {
    if (s->t >= first_turn || s->t < lane1_end - 1.0) continue;
    EXPECT_NEAR(follow_inner_product(*s->find(2), *s->find(1)), 1.0, 0.3)
        << "robot 2 not ahead at the end of the first lane, t = " << s->t;
    ++lane1_last;
  }
  EXPECT_GE(lane1_last, 10);
  // Judged on three stretches after turns (each 6.5-14.6 s long) and on the first lane for robot 3.
  EXPECT_GE(judged2, 100);
  EXPECT_GE(judged3, 280);
  expect_no_collision(run);

  // Without the way-round rule robot 2 stays straight behind on the first lane.
  RunSpec off{"graphs/paper/real3_leader_following.yaml"};
  off.overrides.push_back("nmpfc_2.lambda_side=0");
  const ScenarioRun behind = run_graph(off);
  double off_ip = 0;
  int off_n = 0;
  for (const Sample* s : straight_stretches(behind, 1, 0.0, first_turn, settle, 5.0, 0.4)) {
    off_ip += follow_inner_product(*s->find(2), *s->find(1));
    ++off_n;
  }
  ASSERT_GT(off_n, 0);
  EXPECT_LT(off_ip / off_n, -0.9) << "robot 2 gets ahead without the rule: the test shows nothing";
  std::printf(
      "[real3] %.0f s in %.2f s wall, settle %.2f s, judged %d (robot 2) %d (robot 3), first lane robot 2 "
      "mean u.V~ %.2f over %d samples, >= 0.7 from %.2f s (lane judged to %.2f s, first turn %.2f s); "
      "without the way-round rule mean %.2f\n",
      run.sim_s, run.wall_s, settle, judged2, judged3, lane1_n ? lane1_ip / lane1_n : 0.0, lane1_n,
      lane1_ahead, lane1_end, first_turn, off_ip / off_n);
}

// Boxes and walls in the NMPFC's obstacle term (graphs/target_loss/box_and_wall.yaml): Track mode,
// robot 2's way to its place crosses a box, the ball lies 0.7 m from the east wall. With the box
// (plant.boxes) and the field (nmpfc `walls`) in the cost, no contact and the team converges at
// D_val, every robot clear of the wall; without them (lambda_4 = 0 and no obstacle close zone:
// what the NMPFC did before it knew boxes and walls) robot 2 hits the box and robot 3 the wall.
TEST(Obstacles, TrackModeKeepsOffABoxAndAWall) {
  const ScenarioRun run = run_graph({"graphs/target_loss/box_and_wall.yaml"});
  ASSERT_FALSE(run.samples.empty());
  expect_no_collision(run);
  const Sample& last = run.samples.back();
  for (const auto& r : last.robots) {
    EXPECT_NEAR(std::hypot(r.pose.x - last.ball.position.x, r.pose.y - last.ball.position.y), kDVal, 0.1)
        << "robot " << r.id;
    EXPECT_LE(r.pose.x, 6.0 - 0.55 + 0.05) << "robot " << r.id << " within the wall's close zone";
  }
  RunSpec blind{"graphs/target_loss/box_and_wall.yaml"};
  for (const char* id : {"1", "2", "3"})
    for (const char* set : {".lambda_4=0", ".d_close_o=0.001"})
      blind.overrides.push_back(std::string("nmpfc_") + id + set);
  const ScenarioRun hit = run_graph(blind);
  int box = 0, wall = 0;
  for (const auto& c : hit.contacts) {
    box += c.b == -1;  // static shapes are -(index + 1): the box, then walls north, south, east, west
    wall += c.b <= -2;
  }
  EXPECT_GE(box, 1) << "the box was not in the way";
  EXPECT_GE(wall, 1) << "the wall was not in the way";
  std::printf("[box_and_wall] avoiding: %u contacts; blind: %d with the box, %d with a wall\n",
              run.collisions_total, box, wall);
}

// The Track-mode trap behind a barrier's gap (graphs/target_loss/behind_the_gap.yaml): robot 3
// straight behind the 0.4 m gap, the ball still 5.9 m away on the other side, robots 1 and 2 at
// it. With its approach detour robot 3 goes round the barrier's end (between it and the wall)
// and the team ends converged, no contact; without (nmpfc_3.detour=false: the paper's cost
// alone) it stays in front of the gap, more than 4 m from the ball.
TEST(Obstacles, DetourLeavesTheTrapBehindAGap) {
  const ScenarioRun run = run_graph({"graphs/target_loss/behind_the_gap.yaml"});
  ASSERT_FALSE(run.samples.empty());
  expect_no_collision(run);
  EXPECT_TRUE(run.switches.empty());  // Track all along: the mates see the ball
  expect_converged(run);
  const auto at_d_val = [](const Sample& s) {
    const msgs::RobotState* r = s.find(3);
    return std::fabs(std::hypot(r->pose.x - s.ball.position.x, r->pose.y - s.ball.position.y) - kDVal) < 0.1;
  };
  double reached = -1;
  for (const auto& s : run.samples)
    if (reached < 0 && at_d_val(s)) reached = s.t;
  EXPECT_GT(reached, 0);
  EXPECT_LT(reached, 15.0);

  RunSpec trap{"graphs/target_loss/behind_the_gap.yaml"};
  trap.overrides.push_back("nmpfc_3.detour=false");
  const ScenarioRun stuck = run_graph(trap);
  ASSERT_FALSE(stuck.samples.empty());
  const Sample& end = stuck.samples.back();
  const msgs::RobotState* r3 = end.find(3);
  const double left = std::hypot(r3->pose.x - end.ball.position.x, r3->pose.y - end.ball.position.y);
  EXPECT_GT(left, 4.0) << "robot 3 got out without the detour: the test shows nothing";
  EXPECT_LT(r3->pose.x, -2.3) << "still behind the barrier";
  const Sample& fin = run.samples.back();
  const msgs::RobotState* f3 = fin.find(3);
  std::printf(
      "[behind_the_gap] detour: robot 3 at D_val +- 0.1 m at %.2f s, ends %.3f m from the ball, "
      "%u contacts; without: ends %.3f m from it at (%.2f, %.2f), %u contacts\n",
      reached, std::hypot(f3->pose.x - fin.ball.position.x, f3->pose.y - fin.ball.position.y),
      run.collisions_total, left, r3->pose.x, r3->pose.y, stuck.collisions_total);
}

}  // namespace cohort::target_loss_test
