// Data into and out of a running graph: the two interfaces the executor (framework/exec) wires.
//
// A Sink takes published samples out: the recorder, the tracer, the DDS writer, the live server.
// A Source puts samples in: a recording, the DDS reader.
// Both are plain interfaces here, so the libraries that implement them (framework/record, ...)
// depend on core only, not on the executor.
#pragma once

#include <cstdint>
#include <exception>
#include <string>

#include "framework/core/msg_type.h"

namespace cohort {

/// One output port of a running graph, as sinks see it.
struct Topic {
  std::string name;               ///< "component.port"
  int index = 0;                  ///< position in the executor's topics(): a key for per-topic state
  int component = 0;              ///< producing instance index
  int output = 0;                 ///< output index in the instance's schema
  const MsgType* type = nullptr;  ///< message type of the port
  const Slot* slot = nullptr;     ///< the port's slot: its latest sample
};

/// Receives the samples published on the topics it is subscribed to (Executor::subscribe).
///
/// Contract: on_sample runs on the loop thread, right after the producing component's step,
/// once per publish. `sample` is the producer's slot: it is valid only during the call and is
/// overwritten by the next publish, so a sink copies or encodes what it keeps before returning,
/// and returns quickly (a slow sink slows the run; hand work to a thread of your own).
class Sink {
 public:
  virtual ~Sink() = default;
  /// Called once for each topic when the sink is subscribed to it, before the run starts.
  virtual void on_subscribe(const Topic& topic) { (void)topic; }
  /// Called for each published sample of a subscribed topic.
  virtual void on_sample(const Topic& topic, const Slot& sample) = 0;
  /// The run went back to its start to run again up to a time (Executor::run seeking backwards):
  /// what the sink counted of the samples so far is void, they will be published again. A sink
  /// that writes what it gets somewhere (the recorder) is not subscribed to a run that seeks back.
  virtual void on_rewind() {}
};

/// The staging slot of one external channel: what a source fills. The executor publishes its
/// latest sample on the channel when the channel's turn comes in the tick (see Source).
class Source;

struct Inlet {
  std::string topic;       ///< "component.port": the channel as the graph names it
  Slot* staged = nullptr;  ///< fill data, set stamp_ns (<= the tick's time), then ++seq
  /// Set by a source that provides this channel on demand (Source::settle); null otherwise.
  Source* on_demand = nullptr;
};

/// Provides the samples of external channels (a graph's `external:` list).
///
/// Before each tick the executor calls advance_to(now) on every source; the source writes into
/// the inlets of its channels the samples due at or before now (the latest one counts: an inlet
/// holds one sample, as an output slot does). The executor then publishes each channel as if a
/// component produced it, which is the one rule for what a consumer sees of outside data:
/// - a sample stamped before the tick was produced at an earlier time: every consumer of the
///   tick reads it;
/// - a sample stamped at the tick is published at its producer's place in the tick's order, by
///   default that of a component with direct feedthrough (consumers without feedthrough step
///   before it and still read the previous sample, the others after it and read this one). A
///   source that re-creates a recorded run gives each producer the place it had
///   (ExternalSpec::feedthrough and ::position).
/// Thrown by Source::settle when the run is stopped while it waits: the consumer does not step
/// on inputs it has not got, and Executor::run ends the run there, stopped.
class RunStopped : public std::exception {
 public:
  const char* what() const noexcept override { return "the run was stopped"; }
};

class Source {
 public:
  virtual ~Source() = default;
  /// Called before each tick at now_ns [ns]; throws std::runtime_error on data it cannot use.
  virtual void advance_to(std::int64_t now_ns) = 0;
  /// For the inlets it set on_demand on: called on the loop thread before each step of a
  /// consumer of `inlet` at now_ns [ns]. this_tick: the channel's producer steps before that
  /// consumer within the tick, so a sample it produces at now_ns counts; otherwise only samples
  /// stamped before now_ns do. The source stages the latest sample the consumer must read, if it
  /// is not staged yet, and may block until it knows which one that is (a process of a split
  /// graph waiting on its peers). Throws std::runtime_error when it can never know, and
  /// RunStopped when the run's stop flag ended the wait.
  virtual void settle(Inlet& inlet, std::int64_t now_ns, bool this_tick) {
    (void)inlet;
    (void)now_ns;
    (void)this_tick;
  }
  /// Goes back to where it stood before the first advance_to of a run that starts at start_ns
  /// [ns], so the run can be executed again from there (a seek backwards); false when it cannot
  /// (live data does not rewind).
  virtual bool rewind(std::int64_t start_ns) {
    (void)start_ns;
    return false;
  }
};

}  // namespace cohort
