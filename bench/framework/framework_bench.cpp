// Framework costs: one message hop between two components, and the scheduler's overhead per
// component step. Budget: <= 100 ns a hop for a small message.
#include <benchmark/benchmark.h>

#include "components/msgs/geometry.h"
#include "framework/core/context.h"
#include "framework/exec/executor.h"

using namespace cohort;

namespace {

/// Publishes a pose that changes every step.
class Producer : public Component {
 public:
  explicit Producer(Builder& b) : out_(b.output<msgs::Pose2>("out", "pose")) { b.feedthrough(false); }
  void step(Context& ctx) const override {
    msgs::Pose2& p = ctx.write(out_);
    p.x += 1.0;
  }

 private:
  OutputPort<msgs::Pose2> out_;
};

/// Reads the pose and keeps a running sum in its state.
class Consumer : public Component {
 public:
  explicit Consumer(Builder& b)
      : in_(b.input<msgs::Pose2>("in", "pose")), sum_(b.state<double>("sum", 0.0)) {}
  void step(Context& ctx) const override {
    if (const msgs::Pose2* p = ctx.get(in_)) ctx.state(sum_) += p->x;
  }

 private:
  InputPort<msgs::Pose2> in_;
  StateHandle<double> sum_;
};

/// Does nothing: what is left is the scheduler.
class Idle : public Component {
 public:
  explicit Idle(Builder&) {}
  void step(Context&) const override {}
};

Registry make_registry() {
  Registry r;
  r.add<Producer>("producer", "");
  r.add<Consumer>("consumer", "");
  r.add<Idle>("idle", "");
  return r;
}

GraphSpec chain(int pairs) {
  GraphSpec g;
  g.clock.step_ns = 1000000;
  g.clock.duration_s = 0;
  for (int i = 0; i < pairs; ++i) {
    g.components.push_back({"p" + std::to_string(i), "producer", 1000, "", {}, {}});
    g.components.push_back({"c" + std::to_string(i), "consumer", 1000, "", {}, {}});
    g.connections.push_back({"p" + std::to_string(i), "out", "c" + std::to_string(i), "in", {}});
  }
  return g;
}

}  // namespace

// The hop itself: a producer writes through its context, a consumer reads through its own.
static void BM_MessageHop(benchmark::State& state) {
  const Registry reg = make_registry();
  Executor ex(chain(1), reg);
  Context& a = ex.context(0);
  Context& b = ex.context(1);
  const OutputPort<msgs::Pose2> out{0};
  const InputPort<msgs::Pose2> in{0};
  double sink = 0;
  for (auto _ : state) {
    a.write(out).x += 1.0;
    const msgs::Pose2* p = b.get(in);
    sink += p->x;
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MessageHop);

// A hop as the executor runs it: producer step + consumer step in one tick (two steps a hop).
static void BM_ExecutorHop(benchmark::State& state) {
  const Registry reg = make_registry();
  const int pairs = static_cast<int>(state.range(0));
  Executor ex(chain(pairs), reg);
  for (auto _ : state) ex.tick();
  state.SetItemsProcessed(state.iterations() * pairs);
  state.counters["ns_per_hop"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * pairs,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ExecutorHop)->Arg(1)->Arg(10)->Arg(100);

// Scheduler overhead per component step: N idle components stepped every tick.
static void BM_SchedulerStep(benchmark::State& state) {
  const Registry reg = make_registry();
  GraphSpec g;
  g.clock.step_ns = 1000000;
  const int n = static_cast<int>(state.range(0));
  for (int i = 0; i < n; ++i) g.components.push_back({"i" + std::to_string(i), "idle", 1000, "", {}, {}});
  Executor ex(g, reg);
  for (auto _ : state) ex.tick();
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_SchedulerStep)->Arg(1)->Arg(10)->Arg(100);

// Same, with a multi-rate graph: most components skip most ticks.
static void BM_SchedulerMultiRate(benchmark::State& state) {
  const Registry reg = make_registry();
  GraphSpec g;
  g.clock.step_ns = 1000000;
  for (int i = 0; i < 100; ++i)
    g.components.push_back({"i" + std::to_string(i), "idle", i % 2 ? 1000.0 : 10.0, "", {}, {}});
  Executor ex(g, reg);
  for (auto _ : state) ex.tick();
  state.SetItemsProcessed(state.iterations() * 100);
}
BENCHMARK(BM_SchedulerMultiRate);
