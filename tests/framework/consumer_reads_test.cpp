// Which steps of a producer the consumers in other processes read (framework/exec/consumer_reads.h),
// which decides what a lockstep process sends.
#include <gtest/gtest.h>

#include <algorithm>

#include "framework/exec/consumer_reads.h"
#include "tests/support/graph_run.h"

using namespace cohort;

namespace {

TEST(ConsumerReads, AStepIsNeededWhenSomeReadSeesItAndNotTheNextStep) {
  TopicReads same_tick;  // a consumer every 4 ticks after the producer in the tick: reads tick k
  same_tick.reads = {{4, true}};
  EXPECT_TRUE(same_tick.needed(0, 1));
  EXPECT_FALSE(same_tick.needed(1, 2));
  EXPECT_FALSE(same_tick.needed(3, 4));  // the read at 4 sees the step at 4
  EXPECT_TRUE(same_tick.needed(3, 5));   // ... unless the producer's next step comes after it
  EXPECT_TRUE(same_tick.needed(4, 5));
  TopicReads before;  // the consumer before the producer in the tick: its read at k sees k - 1
  before.reads = {{4, false}};
  EXPECT_FALSE(before.needed(0, 1));
  EXPECT_TRUE(before.needed(3, 4));
  EXPECT_FALSE(before.needed(4, 5));
  TopicReads both;
  both.reads = {{4, true}, {4, false}};
  EXPECT_TRUE(both.needed(3, 4));
  EXPECT_TRUE(both.needed(4, 5));
  EXPECT_FALSE(both.needed(5, 6));
}

TEST(ConsumerReads, Sim1) {
  const auto spec = cohort::testing::load_test_graph("graphs/paper/sim1_convergence.yaml", {}, std::nullopt);
  ASSERT_TRUE(spec);
  const Registry& reg = cohort::testing::all_components();
  const std::vector<CrossTopic> cross = cross_topics(*spec, reg);
  const std::vector<TopicReads> reads = consumer_reads(*spec, reg, cross);
  ASSERT_EQ(reads.size(), cross.size());
  auto of = [&](const std::string& topic) {
    const auto it =
        std::find_if(cross.begin(), cross.end(), [&](const CrossTopic& t) { return t.topic == topic; });
    return reads.at(static_cast<std::size_t>(it - cross.begin()));
  };
  // The plant (100 Hz, no feedthrough, first in the tick) is read by each robot's camera and
  // estimator (25 Hz) and NMPFC (10 Hz) in the same tick: about a third of its steps.
  const TopicReads states = of("plant.states");
  EXPECT_EQ(states.producer_period_ticks, 10u);
  EXPECT_EQ(states.reads.size(), 9u);
  for (const auto& r : states.reads) EXPECT_TRUE(r.this_tick);
  int read = 0;
  for (std::uint64_t s = 0; s < 1000; s += 10) read += states.needed(s, s + 10) ? 1 : 0;
  EXPECT_EQ(read, 30);  // ticks 0, 40, 80, 100, 120, 160, 200, ...: 25 + 10 - 5 in one second
  // An NMPFC's command is read by the plant, which steps before it: every one is needed.
  const TopicReads cmd = of("nmpfc_1.cmd");
  ASSERT_EQ(cmd.reads.size(), 1u);
  EXPECT_FALSE(cmd.reads[0].this_tick);
  EXPECT_EQ(cmd.reads[0].period_ticks, 10u);
  EXPECT_TRUE(cmd.needed(100, 200));
}

}  // namespace
