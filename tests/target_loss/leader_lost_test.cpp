// The leader falls silent (graphs/target_loss/leader_lost.yaml): another robot leads within
// t_leader plus one period, the search goes on under it with the formation kept, and nobody runs
// into the silent robot. Short enough to run under the sanitizers too.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/target_loss/scenario_checks.h"

namespace cohort::target_loss_test {

using msgs::FormationMode;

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

}  // namespace cohort::target_loss_test
