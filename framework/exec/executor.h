// The scheduler: runs a validated graph on a simulated or a wall clock, and owns the one run loop
// that `cohort run`, `cohort replay --graph` and `cohort rerun` use.
//
// Time advances in ticks of clock.step. A component steps on the ticks its period falls on,
// first at t = 0. Within a tick, components without direct feedthrough step first (graph order),
// the others in topological order (framework/core/schedule.h). Inputs read the latest sample
// published at or before the tick. A simulated run is a pure function of graph, seed and what
// its sources provide.
//
// Data into and out of the graph (framework/core/io.h): sources registered with add_source()
// fill the inlets of the graph's external channels before each tick, and the executor publishes
// them at their producer's place in the tick; sinks subscribed to topics (output ports, and
// external channels too) receive every publish.
//
// Seeking (RunOptions::gate asking for a time): the run goes ahead to it as fast as possible,
// or, when the time lies behind, starts over (every instance, external channel and source back
// to where the run began; sinks told through Sink::on_rewind) and runs up to it. A simulated run
// is deterministic, so the state reached is exactly that of a run that never went back.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/core/context.h"
#include "framework/core/graph_spec.h"
#include "framework/core/io.h"
#include "framework/core/registry.h"
#include "framework/core/run_gate.h"

namespace cohort {

struct RunOptions {
  /// Time of the last tick, inclusive [ns]; unset: the graph's clock.duration (0 there: until
  /// stopped).
  std::optional<std::int64_t> end_ns;
  /// Simulated clock: simulated seconds per wall second; 0 runs as fast as possible. The wall
  /// clock always runs at 1 and skips ticks a step overran.
  double rate = 0;
  const std::atomic<bool>* stop = nullptr;  ///< set from elsewhere (a signal, a sink) to end early
  /// Consulted before each tick when set (the live server's pause, step, rate and seek services).
  /// It may block while the run is held (and must then return soon after *stop is set), and may
  /// change `rate` for the ticks that follow (a wall-clock run keeps rate 1; a new rate restarts
  /// pacing). What it returns says whether pacing restarts and where to seek first
  /// (core/run_gate.h); after a seek it is consulted again before the next tick. Seeking
  /// backwards needs every source to rewind (Source::rewind), else run() throws
  /// std::logic_error; a seek past the end ends the run there.
  std::function<GateAction(double& rate)> gate;
  /// Called about every progress_period_s of wall time with simulated and wall seconds.
  std::function<void(double sim_s, double wall_s)> progress;
  double progress_period_s = 0.1;
};

struct RunResult {
  double start_s = 0;  ///< simulated time of the first tick run [s]
  double sim_s = 0;    ///< simulated time of the last tick run [s]
  double wall_s = 0;   ///< wall time taken [s]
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
  /// Builds every instance and wires it, with a producer for each external channel; the spec
  /// must have passed the loader's validation (with the external channels' types resolved).
  Executor(const GraphSpec& spec, const Registry& registry);
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  // --- introspection -----------------------------------------------------------------------
  /// Number of component instances (external producers are not instances).
  std::size_t size() const { return nodes_.size(); }
  const std::string& name(std::size_t i) const;
  const ComponentSchema& schema(std::size_t i) const;
  Context& context(std::size_t i);
  const Context& context(std::size_t i) const;
  /// Instance index by name, or -1.
  int find(const std::string& name) const;
  /// Step order of the instances within a tick (external producers left out).
  std::vector<int> order() const;
  /// Every output port of every instance, in instance then port order.
  const std::vector<Topic>& topics() const { return topics_; }
  int find_topic(const std::string& name) const;
  /// The graph's external channels as topics ("component.port" as the provider names them;
  /// indexes after those of topics(), component and output -1), in the order of `external:`.
  /// Their samples are published where their producer stands in the tick; sinks subscribe to
  /// them like outputs.
  const std::vector<Topic>& external_topics() const { return external_topics_; }
  const GraphSpec& spec() const { return spec_; }
  const InstanceStats& stats(std::size_t i) const;
  std::int64_t period_ns(std::size_t i) const;

  // --- data out: sinks ---------------------------------------------------------------------
  /// Subscribes `sink` to topic `topic` (index in topics() or external_topics()): from now on it
  /// receives every publish there (see Sink). The sink must outlive the executor's runs.
  void subscribe(int topic, Sink& sink);
  /// Subscribes `sink` to every topic of topics() for which wants(topic) holds; returns how many.
  std::size_t subscribe(Sink& sink, const std::function<bool(const Topic&)>& wants);
  /// Subscribes a function, kept by the executor (a sink for tests and small tools).
  void subscribe(int topic, std::function<void(const Topic&, const Slot&)> on_sample);
  /// Measure wall time spent in each step() (off by default: reading the clock has a cost).
  void set_profiling(bool on) { profiling_ = on; }

  // --- data in: sources --------------------------------------------------------------------
  /// The inlet of external channel `topic`, or nullptr when the graph lists no such channel.
  Inlet* inlet(const std::string& topic);
  /// Every external channel's inlet, in the order of the graph's `external:` list.
  std::vector<Inlet*> inlets();
  /// Registers a source: advance_to(now) is called before each tick. It must outlive the runs.
  void add_source(Source& source) { sources_.push_back(&source); }

  // --- running -----------------------------------------------------------------------------
  /// Time of the next tick [ns].
  std::int64_t now_ns() const { return static_cast<std::int64_t>(tick_) * step_ns_; }
  std::int64_t step_ns() const { return step_ns_; }
  /// Before the first tick: starts the clock at the first tick at or after t_ns [ns] instead of
  /// at 0 (a replay from --start). Each component keeps the phase it has in a run from 0: it
  /// first steps on the first tick at or after that start that its period falls on.
  void start_at(std::int64_t t_ns);
  /// Time of the first tick of the run [ns] (0, or as start_at() placed it).
  std::int64_t start_ns() const { return static_cast<std::int64_t>(start_tick_) * step_ns_; }
  /// Advances the sources to now_ns(), runs one tick there, and advances the clock by one step.
  void tick();
  /// The run loop: ticks until options.end_ns (or the graph's duration) or the stop flag, paced
  /// as options.rate and the clock mode say.
  RunResult run(const RunOptions& options);

 private:
  struct Node;
  struct External;
  void build_externals();
  void wire(const ConnectionSpec& c, Slot& from, int to);
  External* external(const std::string& producer) const;
  Slot& producer_slot(const ConnectionSpec& c);
  void compute_order();
  void collect_demands();
  void step_node(Node& n);
  std::uint64_t end_tick(const RunOptions& o) const;
  void place_clock(std::uint64_t tick);  // the next tick, and each instance's first step from it
  std::uint64_t seek_to(std::int64_t t_ns, std::uint64_t last, const std::atomic<bool>* stop);
  void rewind();
  void remember(Sink& sink);
  GraphSpec spec_;
  std::vector<std::unique_ptr<Node>> nodes_;
  std::vector<std::unique_ptr<External>> externals_;
  struct Step {
    Node* node;     // an instance, or
    External* ext;  // an external producer
  };
  std::vector<Step> order_;  // step order within a tick
  std::vector<Topic> topics_;
  std::vector<Topic> external_topics_;
  std::vector<Source*> sources_;
  std::vector<Sink*> sinks_;  // every sink subscribed, once
  std::vector<std::unique_ptr<Sink>> owned_sinks_;
  std::int64_t step_ns_ = 1;
  std::uint64_t tick_ = 0;
  std::uint64_t start_tick_ = 0;  // the first tick of the run
  std::int64_t start_ns_ = 0;     // what start_at() was given, for sources rewinding
  bool profiling_ = false;
};

}  // namespace cohort
