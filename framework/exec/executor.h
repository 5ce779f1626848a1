// The scheduler: runs a validated graph on a simulated or a wall clock.
//
// Time advances in ticks of clock.step. A component steps on the ticks its period falls on,
// first at t = 0. Within a tick, components without direct feedthrough step first (graph order),
// the others in topological order (framework/core/schedule.h). Inputs read the latest sample
// published at or before the tick. A simulated run is a pure function of graph and seed.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "framework/core/context.h"
#include "framework/core/graph_spec.h"
#include "framework/core/registry.h"

namespace cohort {

/// One output port of one instance: what a recorder, a bridge or the live page subscribes to.
struct Topic {
  std::string name;   ///< "component.port"
  int component = 0;  ///< instance index
  int output = 0;     ///< output index in the instance's schema
  const MsgType* type = nullptr;
  const Slot* slot = nullptr;
};

struct RunOptions {
  double duration_s = 0;                    ///< 0: the graph's clock.duration
  bool realtime = false;                    ///< simulated clock paced to wall time
  const std::atomic<bool>* stop = nullptr;  ///< set from elsewhere (a signal) to end early
  /// Called about every progress_period_s of wall time with simulated and wall seconds.
  std::function<void(double sim_s, double wall_s)> progress;
  double progress_period_s = 0.1;
};

struct RunResult {
  double sim_s = 0;   ///< simulated time reached [s]
  double wall_s = 0;  ///< wall time taken [s]
  std::uint64_t ticks = 0;
  std::uint64_t late_ticks = 0;  ///< wall clock: ticks skipped because a step overran
  bool stopped = false;          ///< ended by the stop flag
};

/// Per-instance counters.
struct InstanceStats {
  std::uint64_t steps = 0;
  double step_seconds = 0;  ///< wall time spent in step() (only with profiling on) [s]
};

class Executor {
 public:
  /// Builds every instance and wires it; the spec must have passed the loader's validation.
  Executor(const GraphSpec& spec, const Registry& registry);
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  // --- introspection -----------------------------------------------------------------------
  std::size_t size() const { return nodes_.size(); }
  const std::string& name(std::size_t i) const;
  const ComponentSchema& schema(std::size_t i) const;
  Context& context(std::size_t i);
  const Context& context(std::size_t i) const;
  /// Instance index by name, or -1.
  int find(const std::string& name) const;
  /// Step order within a tick.
  const std::vector<int>& order() const { return order_; }
  /// Every output port of every instance, in instance then port order.
  const std::vector<Topic>& topics() const { return topics_; }
  int find_topic(const std::string& name) const;
  const GraphSpec& spec() const { return spec_; }
  const InstanceStats& stats(std::size_t i) const;
  std::int64_t period_ns(std::size_t i) const;

  // --- observing ---------------------------------------------------------------------------
  using Tap = std::function<void(const Topic&, const Slot&)>;
  /// Calls tap right after the producing component's step whenever it wrote the topic.
  void on_publish(int topic, Tap tap);
  /// Measure wall time spent in each step() (off by default: reading the clock has a cost).
  void set_profiling(bool on) { profiling_ = on; }

  // --- running -----------------------------------------------------------------------------
  /// Time of the next tick [ns].
  std::int64_t now_ns() const { return static_cast<std::int64_t>(tick_) * step_ns_; }
  std::int64_t step_ns() const { return step_ns_; }
  /// Before the first tick: starts the clock at the first tick at or after t_ns [ns] instead of
  /// at 0 (a replay from --start). Each component keeps the phase it has in a run from 0: it
  /// first steps on the first tick at or after that start that its period falls on.
  void start_at(std::int64_t t_ns);
  /// Runs one tick at now_ns() and advances the clock by one step.
  void tick();
  /// Runs ticks until the duration is reached or stop is set.
  RunResult run(const RunOptions& options);

 private:
  struct Node;
  void step_node(Node& n);
  GraphSpec spec_;
  std::vector<std::unique_ptr<Node>> nodes_;
  std::vector<int> order_;
  std::vector<Topic> topics_;
  std::int64_t step_ns_ = 1;
  std::uint64_t tick_ = 0;
  bool profiling_ = false;
};

}  // namespace cohort
