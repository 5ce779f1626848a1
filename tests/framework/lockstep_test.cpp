// A graph split into processes (framework/exec/partition.h) and run in lockstep
// (framework/exec/lockstep.h) computes what the whole graph computes: every topic's samples,
// stamps and bytes, equal. Here the "processes" are threads joined by direct calls, so the test
// checks the partition and the lockstep rule alone; tests/dds runs the same over Cyclone DDS
// between real processes.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <thread>
#include <vector>

#include "framework/exec/executor.h"
#include "framework/exec/lockstep.h"
#include "framework/exec/partition.h"
#include "tests/support/graph_run.h"

using namespace cohort;

namespace {

using Samples = std::map<std::string, std::vector<std::pair<std::int64_t, std::vector<std::uint8_t>>>>;

/// Records every publish of every topic of `ex` (stamp and CDR bytes) into `out`.
void record_all(Executor& ex, Samples& out) {
  for (const Topic& t : ex.topics())
    ex.subscribe(t.index, [&out](const Topic& topic, const Slot& s) {
      std::vector<std::uint8_t> bytes;
      topic.type->encode_cdr(s.data, bytes);
      out[topic.name].emplace_back(s.stamp_ns, std::move(bytes));
    });
}

/// Tags components as a team split would: the plant alone, and each robot's by the id its
/// name ends with ("vision_2" -> "robot_2").
GraphSpec tagged(GraphSpec spec) {
  for (ComponentSpec& c : spec.components) {
    const auto us = c.name.rfind('_');
    c.process = us == std::string::npos ? c.name : "robot" + c.name.substr(us);
  }
  return spec;
}

Samples run_whole(const GraphSpec& spec, std::int64_t end_ns) {
  Executor ex(spec, cohort::testing::all_components());
  Samples s;
  record_all(ex, s);
  RunOptions o;
  o.end_ns = end_ns;
  ex.run(o);
  return s;
}

/// One process of the split run, joined to the others by direct calls.
struct Process {
  lockstep::Plan plan;
  std::unique_ptr<Executor> ex;
  std::unique_ptr<lockstep::Outbox> outbox;
  std::unique_ptr<lockstep::Inbox> inbox;
  Samples samples;
};

class Team {
 public:
  Team(const GraphSpec& whole, const Registry& reg) {
    for (const std::string& name : process_names(whole)) {
      auto p = std::make_unique<Process>();
      p->plan = lockstep::make_plan(whole, name, reg);
      p->ex = std::make_unique<Executor>(partition(whole, name, reg), reg);
      record_all(*p->ex, p->samples);
      procs_[name] = std::move(p);
    }
    for (auto& [name, p] : procs_) {
      Process* self = p.get();
      p->outbox = std::make_unique<lockstep::Outbox>(
          *p->ex, p->plan, [this, self](std::size_t i, const Slot& s) { send(*self, i, s); });
      p->inbox = std::make_unique<lockstep::Inbox>(*p->ex, p->plan, [this, self] { tell(*self); });
    }
  }

  Samples run(std::int64_t end_ns) {
    std::vector<std::thread> threads;
    for (auto& [name, p] : procs_)
      threads.emplace_back([this, end_ns, p = p.get()] {
        RunOptions o;
        o.end_ns = end_ns;
        p->ex->run(o);
        tell(*p);
      });
    for (auto& t : threads) t.join();
    Samples all;
    for (auto& [name, p] : procs_)
      for (auto& [topic, s] : p->samples) all[topic] = s;
    return all;
  }

 private:
  void send(const Process& from, std::size_t i, const Slot& s) {
    const CrossTopic& t = from.plan.exports[i];
    for (const std::string& name : t.consumers) {
      Process& to = *procs_.at(name);
      for (std::size_t k = 0; k < to.plan.imports.size(); ++k)
        if (to.plan.imports[k].topic == t.topic) to.inbox->deliver(k, s.stamp_ns, s.data);
    }
  }
  void tell(const Process& from) {
    const lockstep::Report r = from.outbox->report();
    for (const std::string& name : from.plan.receivers) procs_.at(name)->inbox->report(from.plan.process, r);
  }
  std::map<std::string, std::unique_ptr<Process>> procs_;
};

void expect_same(const Samples& whole, const Samples& split) {
  ASSERT_EQ(whole.size(), split.size());
  for (const auto& [topic, s] : whole) {
    ASSERT_TRUE(split.count(topic)) << topic;
    const auto& t = split.at(topic);
    ASSERT_EQ(s.size(), t.size()) << topic;
    for (std::size_t i = 0; i < s.size(); ++i) {
      ASSERT_EQ(s[i].first, t[i].first) << topic << " sample " << i;
      ASSERT_EQ(s[i].second, t[i].second) << topic << " sample " << i << " at " << s[i].first << " ns";
    }
  }
}

TEST(Partition, ProcessKeepsItsComponentsAndReadsTheRestAsExternalChannels) {
  const auto spec = cohort::testing::load_test_graph("graphs/paper/sim1_convergence.yaml", {}, std::nullopt);
  ASSERT_TRUE(spec);
  const GraphSpec whole = tagged(*spec);
  EXPECT_EQ(process_names(whole), (std::vector<std::string>{"robot_1", "robot_2", "robot_3", "plant"}));
  const GraphSpec r2 = partition(whole, "robot_2", cohort::testing::all_components());
  std::vector<std::string> names, external;
  for (const auto& c : r2.components) names.push_back(c.name);
  for (const auto& x : r2.external) external.push_back(x.topic);
  EXPECT_EQ(names, (std::vector<std::string>{"vision_2", "estimator_2", "nmpfc_2"}));
  // The plant's outputs and the mates' cameras, each listed once.
  EXPECT_EQ(external,
            (std::vector<std::string>{"plant.states", "plant.ball", "plant.obstacles", "plant.boxes",
                                      "vision_1.observation", "vision_3.observation"}));
  // The plant (no feedthrough) first, then the whole graph's order.
  EXPECT_EQ(r2.order.front(), "plant");
  EXPECT_THROW(partition(whole, "robot_9", cohort::testing::all_components()), std::invalid_argument);

  const auto cross = cross_topics(whole, cohort::testing::all_components());
  const auto cmd =
      std::find_if(cross.begin(), cross.end(), [](const CrossTopic& t) { return t.topic == "nmpfc_1.cmd"; });
  ASSERT_NE(cmd, cross.end());
  EXPECT_EQ(cmd->process, "robot_1");
  EXPECT_EQ(cmd->consumers, (std::vector<std::string>{"plant"}));
  EXPECT_EQ(cmd->period_ticks, 100u);  // 10 Hz on a 1 ms clock
}

TEST(Partition, TheGraphsOwnExternalChannelsGoOnlyToTheProcessThatReadsThem) {
  const auto spec = cohort::testing::load_test_graph("graphs/paper/sim1_convergence.yaml", {}, std::nullopt);
  ASSERT_TRUE(spec);
  GraphSpec whole = tagged(*spec);
  ExternalSpec ext;
  ext.topic = "outside.states";
  whole.external.push_back(ext);
  ConnectionSpec c;
  c.from_component = "outside";
  c.from_port = "states";
  c.to_component = "nmpfc_1";
  c.to_port = "team";
  whole.external_connections.push_back(c);
  auto topics = [](const GraphSpec& part) {
    std::vector<std::string> t;
    for (const auto& x : part.external) t.push_back(x.topic);
    return t;
  };
  const std::vector<std::string> r1 = topics(partition(whole, "robot_1", cohort::testing::all_components()));
  EXPECT_EQ(std::count(r1.begin(), r1.end(), "outside.states"), 1) << r1.size();
  const std::vector<std::string> r2 = topics(partition(whole, "robot_2", cohort::testing::all_components()));
  EXPECT_EQ(std::count(r2.begin(), r2.end(), "outside.states"), 0);
}

TEST(Partition, AGivenStepOrderThatBreaksTheRulesIsRefused) {
  const auto spec = cohort::testing::load_test_graph("graphs/paper/sim1_convergence.yaml", {}, std::nullopt);
  ASSERT_TRUE(spec);
  GraphSpec part = partition(tagged(*spec), "robot_1", cohort::testing::all_components());
  std::reverse(part.order.begin(), part.order.end());  // the plant (no feedthrough) last
  EXPECT_THROW(Executor(part, cohort::testing::all_components()), std::invalid_argument);
  part.order.pop_back();
  EXPECT_THROW(Executor(part, cohort::testing::all_components()), std::invalid_argument);
}

TEST(Lockstep, Sim1SplitIntoFourProcessesComputesWhatOneProcessComputes) {
  const auto spec = cohort::testing::load_test_graph("graphs/paper/sim1_convergence.yaml", {}, std::nullopt);
  ASSERT_TRUE(spec);
  const GraphSpec whole = tagged(*spec);
  const std::int64_t end_ns = 1'500'000'000;  // 15 NMPFC steps, 38 camera frames
  const Samples one = run_whole(whole, end_ns);
  Team team(whole, cohort::testing::all_components());
  const Samples split = team.run(end_ns);
  expect_same(one, split);
  EXPECT_EQ(one.at("nmpfc_3.cmd").size(), 16u);
}

TEST(Lockstep, AStopDuringAWaitEndsTheRunBeforeTheConsumerSteps) {
  // robot_1 alone: its peers never deliver, so its first consumer of the plant waits until the
  // stop ends the wait; nothing that needed the plant's sample may step.
  const auto spec = cohort::testing::load_test_graph("graphs/paper/sim1_convergence.yaml", {}, std::nullopt);
  ASSERT_TRUE(spec);
  const GraphSpec whole = tagged(*spec);
  const Registry& reg = cohort::testing::all_components();
  const lockstep::Plan plan = lockstep::make_plan(whole, "robot_1", reg);
  Executor ex(partition(whole, "robot_1", reg), reg);
  Samples samples;
  record_all(ex, samples);
  std::atomic<bool> stop{false};
  lockstep::Outbox outbox(ex, plan, [](std::size_t, const Slot&) {});
  lockstep::Inbox inbox(
      ex, plan, [] {}, &stop);
  std::thread stopper([&stop] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    stop = true;
  });
  RunOptions o;
  o.stop = &stop;
  const RunResult r = ex.run(o);
  stopper.join();
  EXPECT_TRUE(r.stopped);
  EXPECT_EQ(r.ticks, 0u);
  EXPECT_EQ(samples.count("vision_1.observation"), 0u) << "vision_1 stepped without the plant's states";
  EXPECT_EQ(samples.count("nmpfc_1.cmd"), 0u);
}

TEST(Lockstep, FanInKeepsItsOrderAcrossProcesses) {
  // The integrator example: two noise sources and a constant summed; one source in another
  // process than the sum, the integrator in a third.
  const auto spec = cohort::testing::load_test_graph("graphs/examples/integrator.yaml", {}, std::nullopt);
  ASSERT_TRUE(spec);
  GraphSpec whole = *spec;
  for (std::size_t i = 0; i < whole.components.size(); ++i)
    whole.components[i].process = "p" + std::to_string(i % 3);
  const std::int64_t end_ns = 2'000'000'000;
  const Samples one = run_whole(whole, end_ns);
  Team team(whole, cohort::testing::all_components());
  expect_same(one, team.run(end_ns));
}

}  // namespace
