// Scheduler: order within a tick, rates, latest-sample semantics, determinism.
#include <gtest/gtest.h>

#include <chrono>
#include <map>

#include "framework/exec/executor.h"
#include "framework/graph/loader.h"
#include "tests/framework/test_components.h"

using namespace cohort;

namespace {

GraphSpec load(const std::string& text, const LoadOptions& o = {}) {
  static const Registry reg = testing_components::make_registry();
  Diagnostics d;
  auto s = load_graph_text(text, "inline.yaml", reg, o, d);
  if (!s) {
    std::string all;
    for (const auto& e : d.items()) all += e.str() + "\n";
    ADD_FAILURE() << all;
    return {};
  }
  return *s;
}

const Registry& registry() {
  static const Registry reg = testing_components::make_registry();
  return reg;
}

/// Every published sample as "t topic json", in publish order.
std::vector<std::string> record(Executor& ex) {
  auto log = std::make_shared<std::vector<std::string>>();
  for (std::size_t i = 0; i < ex.topics().size(); ++i)
    ex.subscribe(static_cast<int>(i), [log](const Topic& t, const Slot& s) {
      std::string line = std::to_string(s.stamp_ns) + " " + t.name + " ";
      t.type->to_json(s.data, line);
      log->push_back(line);
    });
  ex.run({});
  return *log;
}

}  // namespace

TEST(Schedule, FeedthroughFollowsConnectionsNotFileOrder) {
  const GraphSpec g = load(R"(
components:
  - {name: last, type: gain}
  - {name: middle, type: gain}
  - {name: src, type: constant}
  - {name: state, type: integrator}
connections:
  - {from: middle.out, to: last.in}
  - {from: src.out, to: middle.in}
  - {from: last.out, to: state.in}
)");
  Executor ex(g, registry());
  std::vector<std::string> names;
  for (int i : ex.order()) names.push_back(ex.name(i));
  // Components without feedthrough first (file order), then the chain in data-flow order.
  EXPECT_EQ(names, (std::vector<std::string>{"src", "state", "middle", "last"}));
}

TEST(Schedule, RatesAndLatestSampleAtOrBeforeTheTick) {
  const GraphSpec g = load(R"(
clock: {step: 0.001, duration: 0.02}
components:
  - {name: slow, type: constant, rate: 100}
  - {name: fast, type: stamp_probe, rate: 1000}
  - {name: tenth, type: stamp_probe, rate: 250}
connections:
  - {from: slow.out, to: fast.in}
  - {from: slow.out, to: tenth.in}
)");
  Executor ex(g, registry());
  std::map<std::int64_t, double> fast_seen;
  ex.subscribe(ex.find_topic("fast.stamp"), [&](const Topic&, const Slot& s) {
    fast_seen[s.stamp_ns] = static_cast<const msgs::Scalar*>(s.data)->value;
  });
  const RunResult r = ex.run({});
  EXPECT_EQ(r.ticks, 21u);                          // t = 0 .. 20 ms inclusive
  EXPECT_EQ(ex.stats(ex.find("slow")).steps, 3u);   // 0, 10, 20 ms
  EXPECT_EQ(ex.stats(ex.find("fast")).steps, 21u);  // every ms
  EXPECT_EQ(ex.stats(ex.find("tenth")).steps, 6u);  // 0, 4, 8, 12, 16, 20 ms
  ASSERT_EQ(fast_seen.size(), 21u);
  for (const auto& [t_ns, stamp] : fast_seen) {
    // The latest sample of a 100 Hz producer published at or before t.
    const double expected = static_cast<double>((t_ns / 10000000) * 10000000) * 1e-9;
    EXPECT_DOUBLE_EQ(stamp, expected) << "at " << t_ns << " ns";
  }
}

TEST(Schedule, StartAtKeepsEachComponentsPhase) {
  const GraphSpec g = load(R"(
clock: {step: 0.001}
components:
  - {name: slow, type: constant, rate: 100}
  - {name: tenth, type: stamp_probe, rate: 250}
connections:
  - {from: slow.out, to: tenth.in}
)");
  Executor ex(g, registry());
  std::vector<std::int64_t> slow, tenth;
  ex.subscribe(ex.find_topic("slow.out"), [&](const Topic&, const Slot& s) { slow.push_back(s.stamp_ns); });
  ex.subscribe(ex.find_topic("tenth.stamp"),
               [&](const Topic&, const Slot& s) { tenth.push_back(s.stamp_ns); });
  ex.start_at(10'500'000);  // 10.5 ms: the clock starts at the next tick, 11 ms
  EXPECT_EQ(ex.now_ns(), 11'000'000);
  while (ex.now_ns() <= 30'000'000) ex.tick();
  // Each steps on the ticks its period falls on, as in a run from 0: 20, 30 ms and 12, 16, .. 28 ms.
  EXPECT_EQ(slow, (std::vector<std::int64_t>{20'000'000, 30'000'000}));
  EXPECT_EQ(tenth, (std::vector<std::int64_t>{12'000'000, 16'000'000, 20'000'000, 24'000'000, 28'000'000}));
  EXPECT_THROW(ex.start_at(0), std::logic_error);
}

TEST(Schedule, NonFeedthroughReadsThePreviousTick) {
  // A feedthrough consumer sees this tick's sample; an integrator (no feedthrough) steps first
  // and so sees what was published in the previous tick.
  const GraphSpec g = load(R"(
clock: {step: 0.01, duration: 0.05}
components:
  - {name: src, type: constant, params: {value: 1.0}}
  - {name: g, type: gain, params: {k: 1.0}}
  - {name: i, type: integrator}
  - {name: probe, type: stamp_probe}
connections:
  - {from: src.out, to: g.in}
  - {from: g.out, to: i.in}
  - {from: g.out, to: probe.in}
)");
  Executor ex(g, registry());
  std::vector<double> stamps, integral;
  ex.subscribe(ex.find_topic("probe.stamp"), [&](const Topic&, const Slot& s) {
    stamps.push_back(static_cast<const msgs::Scalar*>(s.data)->value);
  });
  ex.subscribe(ex.find_topic("i.out"), [&](const Topic&, const Slot& s) {
    integral.push_back(static_cast<const msgs::Scalar*>(s.data)->value);
  });
  ex.run({});
  ASSERT_EQ(stamps.size(), 6u);
  for (std::size_t k = 0; k < stamps.size(); ++k) EXPECT_NEAR(stamps[k], 0.01 * k, 1e-12);
  // i publishes before integrating; at t=0 it has no input yet, then adds 1 * 0.01 per step.
  ASSERT_EQ(integral.size(), 6u);
  EXPECT_DOUBLE_EQ(integral[0], 0.0);
  EXPECT_DOUBLE_EQ(integral[1], 0.0);
  EXPECT_DOUBLE_EQ(integral[2], 0.01);
  EXPECT_DOUBLE_EQ(integral[5], 0.04);
}

TEST(Determinism, SameGraphAndSeedSameOutputs) {
  const std::string text = R"(
clock: {step: 0.001, duration: 0.5, seed: 42}
components:
  - {name: n1, type: noise, rate: 100}
  - {name: n2, type: noise, rate: 500, params: {sigma: 3}}
  - {name: s, type: sum}
  - {name: i, type: integrator}
connections:
  - {from: n1.out, to: s.in}
  - {from: n2.out, to: s.in}
  - {from: s.out, to: i.in}
)";
  const GraphSpec g = load(text);
  Executor a(g, registry()), b(g, registry());
  const auto ra = record(a), rb = record(b);
  ASSERT_GT(ra.size(), 1000u);
  EXPECT_EQ(ra, rb);

  LoadOptions other;
  other.seed = 43;
  Executor c(load(text, other), registry());
  EXPECT_NE(record(c), ra);
}

TEST(Determinism, AddingAComponentKeepsTheOthersRandomStreams) {
  const std::string base = R"(
clock: {step: 0.01, duration: 0.2, seed: 5}
components:
  - {name: n1, type: noise}
)";
  Executor a(load(base), registry());
  Executor b(load(base + "  - {name: extra, type: noise}\n"), registry());
  auto only_n1 = [](std::vector<std::string> v) {
    std::vector<std::string> out;
    for (auto& s : v)
      if (s.find(" n1.out ") != std::string::npos) out.push_back(s);
    return out;
  };
  EXPECT_EQ(only_n1(record(a)), only_n1(record(b)));
}

TEST(Includes, TeamDefinedOnceResolvesArgumentsAndOverrides) {
  const std::string path = std::string(COHORT_SOURCE_DIR) + "/tests/graphs/good/team.yaml";
  Diagnostics d;
  LoadOptions o;
  o.overrides = {"g_3.k=1000", "clock.duration=0.05"};
  auto g = load_graph(path, registry(), o, d);
  ASSERT_TRUE(g) << (d.ok() ? "" : d.items()[0].str());
  ASSERT_EQ(g->components.size(), 7u);
  EXPECT_EQ(g->components[0].name, "src_1");
  EXPECT_EQ(std::get<double>(g->components[0].params.at("value")), 1.0);
  EXPECT_EQ(std::get<double>(g->components[3].params.at("k")), 10.0);    // g_2, from `with`
  EXPECT_EQ(std::get<double>(g->components[5].params.at("k")), 1000.0);  // g_3, from --set
  EXPECT_EQ(g->clock.duration_s, 0.05);
  EXPECT_EQ(g->components[0].process, "member_1");  // the default, from the argument before it
  EXPECT_EQ(g->components[5].process, "member_3");
  EXPECT_EQ(g->components[6].process, "");  // total: untagged
  EXPECT_EQ(g->files.size(), 2u);
  EXPECT_EQ(g->overrides, o.overrides);

  Executor ex(*g, registry());
  double total = 0;
  ex.subscribe(ex.find_topic("total.out"),
               [&](const Topic&, const Slot& s) { total = static_cast<const msgs::Scalar*>(s.data)->value; });
  ex.run({});
  EXPECT_DOUBLE_EQ(total, 1 * 1.0 + 2 * 10.0 + 3 * 1000.0);
}

TEST(Includes, RepeatedOverAListWithPatternConnectionsInListOrder) {
  const std::string path = std::string(COHORT_SOURCE_DIR) + "/tests/graphs/good/team_repeat.yaml";
  Diagnostics d;
  auto g = load_graph(path, registry(), {}, d);
  ASSERT_TRUE(g) << (d.ok() ? "" : d.items()[0].str());
  ASSERT_EQ(g->components.size(), 7u);
  EXPECT_EQ(g->components[2].name, "src_2");
  EXPECT_EQ(std::get<double>(g->components[3].params.at("k")), 10.0);  // g_2, from ${m[1]}
  EXPECT_EQ(g->components[5].process, "member_3");
  std::vector<std::string> into_total;
  for (const auto& c : g->connections)
    if (c.to_component == "total") into_total.push_back(c.from_component);
  EXPECT_EQ(into_total, (std::vector<std::string>{"g_2", "g_3"}));  // the list's order, g_1 left out

  Executor ex(*g, registry());
  double total = 0;
  ex.subscribe(ex.find_topic("total.out"),
               [&](const Topic&, const Slot& s) { total = static_cast<const msgs::Scalar*>(s.data)->value; });
  ex.run({});
  EXPECT_DOUBLE_EQ(total, 2 * 10.0 + 3 * 100.0);
}

TEST(Includes, RepeatedOverMappingsByKey) {
  const std::string text =
      "include:\n"
      "  - file: team/member.yaml\n"
      "    for_each: [{id: 4, gain: 2.0}, {id: 7, gain: 3.0}]\n"
      "    as: m\n"
      "    with: {id: \"${m.id}\", gain: \"${m.gain}\", process: \"p${m.id}\"}\n";
  Diagnostics d;
  auto g = load_graph_text(text, std::string(COHORT_SOURCE_DIR) + "/tests/graphs/good/inline.yaml",
                           registry(), {}, d);
  ASSERT_TRUE(g) << (d.ok() ? "" : d.items()[0].str());
  ASSERT_EQ(g->components.size(), 4u);
  EXPECT_EQ(g->components[2].name, "src_7");
  EXPECT_EQ(std::get<double>(g->components[3].params.at("k")), 3.0);
  EXPECT_EQ(g->components[3].process, "p7");

  Diagnostics bad;
  EXPECT_FALSE(load_graph_text(
      "include:\n  - file: team/member.yaml\n    for_each: [{id: 4}]\n    as: m\n    with: {id: "
      "\"${m.idd}\"}\n",
      std::string(COHORT_SOURCE_DIR) + "/tests/graphs/good/inline.yaml", registry(), {}, bad));
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_NE(bad.items()[0].message.find("'m' has no key 'idd'; its keys: id"), std::string::npos)
      << bad.items()[0].message;
}

TEST(Executor, ReportsWhichComponentFailed) {
  struct Thrower : Component {
    explicit Thrower(Builder&) {}
    void step(Context& ctx) const override {
      if (ctx.time() > 0.015) throw std::runtime_error("boom");
    }
  };
  Registry reg;
  reg.add<Thrower>("thrower", "throws");
  GraphSpec g;
  g.clock.step_ns = 10000000;
  g.clock.duration_s = 1;
  g.components.push_back({"t1", "thrower", 100, "", {}, {}});
  Executor ex(g, reg);
  try {
    ex.run({});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "component 't1' failed at t = 0.020000 s: boom");
  }
}

TEST(Executor, StopFlagEndsTheRun) {
  std::atomic<bool> stop{true};
  Executor ex(load("clock: {duration: 100}\ncomponents:\n  - {name: a, type: constant}\n"), registry());
  RunOptions o;
  o.stop = &stop;
  const RunResult r = ex.run(o);
  EXPECT_TRUE(r.stopped);
  EXPECT_EQ(r.ticks, 0u);
}

TEST(Executor, RealtimePacesTheSimulatedClock) {
  Executor ex(load("clock: {step: 0.01, duration: 0.2}\ncomponents:\n  - {name: a, type: constant}\n"),
              registry());
  RunOptions o;
  o.rate = 1;
  const RunResult r = ex.run(o);
  EXPECT_GE(r.wall_s, 0.19);
  EXPECT_NEAR(r.sim_s, 0.2, 1e-9);
}

/// A sink keeping every sample as "stamp topic json" that forgets them when the run starts over.
struct Transcript final : Sink {
  std::vector<std::string> lines;
  int rewinds = 0;
  void on_sample(const Topic& t, const Slot& s) override {
    std::string line = std::to_string(s.stamp_ns) + " " + t.name + " ";
    t.type->to_json(s.data, line);
    lines.push_back(line);
  }
  void on_rewind() override {
    lines.clear();
    ++rewinds;
  }
};

const char* kNoisy = R"(
clock: {step: 0.001, duration: 0.3, seed: 9}
components:
  - {name: n1, type: noise, rate: 100}
  - {name: n2, type: noise, rate: 500, params: {sigma: 3}}
  - {name: s, type: sum}
  - {name: i, type: integrator}
connections:
  - {from: n1.out, to: s.in}
  - {from: n2.out, to: s.in}
  - {from: s.out, to: i.in}
)";

TEST(Executor, SeeksAheadAndBackReachTheStateOfAPlainRun) {
  const GraphSpec g = load(kNoisy);
  Executor plain(g, registry());
  Transcript a;
  plain.subscribe(a, [](const Topic&) { return true; });
  plain.run({});

  // At 0.2 s back to 0.05 s; at 0.1 s (the second time) ahead to 0.25 s; then on to the end.
  Executor ex(g, registry());
  Transcript b;
  ex.subscribe(b, [](const Topic&) { return true; });
  std::vector<std::int64_t> asked_at;
  RunOptions o;
  o.gate = [&](double&) {
    GateAction act;
    const std::int64_t now = ex.now_ns();
    if (now == 200000000 && b.rewinds == 0) act.seek_ns = 50000000;
    if (now == 100000000 && b.rewinds == 1) act.seek_ns = 250000000;
    if (act.seek_ns) asked_at.push_back(now);
    return act;
  };
  const RunResult r = ex.run(o);
  EXPECT_EQ(asked_at, (std::vector<std::int64_t>{200000000, 100000000}));
  EXPECT_EQ(b.rewinds, 1);
  EXPECT_EQ(b.lines, a.lines);
  EXPECT_EQ(ex.stats(0).steps, plain.stats(0).steps);
  EXPECT_EQ(r.ticks, 200u + 301u);  // 0..199 ms, then 0..300 ms again
}

TEST(Executor, ASeekStopsAtTheTickAtOrBeforeTheTimeAndPastTheEndEndsTheRun) {
  Executor ex(load(kNoisy), registry());
  std::vector<std::int64_t> seen;  // time of the next tick whenever the gate is consulted
  RunOptions o;
  o.gate = [&](double&) {
    seen.push_back(ex.now_ns());
    GateAction act;
    if (seen.size() == 1) act.seek_ns = 100500000;   // between ticks: the one at 100 ms is the last run
    if (seen.size() == 2) act.seek_ns = 5000000000;  // far past the end
    return act;
  };
  const RunResult r = ex.run(o);
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(seen[1], 101000000);
  EXPECT_EQ(seen[2], 301000000);
  EXPECT_EQ(r.ticks, 301u);
  EXPECT_NEAR(r.sim_s, 0.3, 1e-12);
}

TEST(Executor, WallClockSkipsTicksAStepOverran) {
  // One step takes 35 ms of a 10 ms clock: the wall clock skips the ticks it missed instead of
  // falling behind, and the run still ends on time.
  struct Slow : Component {
    explicit Slow(Builder& b) { b.feedthrough(false); }
    void step(Context& ctx) const override {
      if (ctx.step_index() == 2) {
        const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(35);
        while (std::chrono::steady_clock::now() < until) {
        }
      }
    }
  };
  Registry reg;
  reg.add<Slow>("slow", "");
  GraphSpec g;
  g.clock.mode = ClockMode::Wall;
  g.clock.step_ns = 10000000;
  g.clock.duration_s = 0.2;
  g.components.push_back({"s", "slow", 100, "", {}, {}});
  Executor ex(g, reg);
  const RunResult r = ex.run({});
  EXPECT_GE(r.late_ticks, 2u);
  EXPECT_EQ(r.ticks + r.late_ticks, 21u);
  EXPECT_GE(r.wall_s, 0.19);
  EXPECT_LT(r.wall_s, 0.35);
}
