// A wired graph as data: what the loader (framework/graph) produces from a graph file after
// validation and what the executor (framework/exec) runs. Free of YAML on purpose, so a graph can
// also be built in code or from a recording's metadata.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "framework/core/delivery.h"
#include "framework/core/params.h"

namespace cohort {

struct MsgType;

/// A place in a graph file, for messages users read.
struct SourceLoc {
  std::string file;
  int line = 0;    ///< 1-based, 0 when unknown
  int column = 0;  ///< 1-based, 0 when unknown
  std::string str() const;
};

enum class ClockMode {
  Simulated,  ///< one logical time, as fast as possible or paced; deterministic
  Wall,       ///< paced to real time; ticks that are missed are skipped
};

struct ClockSpec {
  ClockMode mode = ClockMode::Simulated;
  std::int64_t step_ns = 1000000;  ///< tick [ns]
  double duration_s = 10.0;        ///< run length [s]; 0 means until stopped
  std::uint64_t seed = 1;          ///< graph seed; each instance derives its own
};

struct ComponentSpec {
  std::string name;
  std::string type;
  double rate_hz = 0;   ///< step rate [Hz] (resolved: the graph's or the component's default)
  std::string process;  ///< process tag for split runs, "" = the main process
  ParamValues params;   ///< as set in the graph (defaults are not filled in)
  SourceLoc loc;
};

struct ConnectionSpec {
  std::string from_component, from_port;
  std::string to_component, to_port;
  SourceLoc loc;
  /// How it travels between processes: its `qos:` key, else its message type's default.
  Delivery delivery = Delivery::State;
  bool delivery_given = false;  ///< set by a `qos:` key
};

/// A channel the graph reads from outside (its top-level `external:` list): no component of the
/// graph produces it; a source chosen when the graph is run provides it (a recording:
/// `cohort replay FILE --graph G`). See framework/core/io.h for where its samples appear in a tick.
struct ExternalSpec {
  std::string topic;              ///< "component.port": producer and port as the provider names them
  const MsgType* type = nullptr;  ///< from the provider; null when loaded without one
  SourceLoc loc;                  ///< its entry in `external:`
  /// Place of its producer within a tick: like a component with direct feedthrough (true, the
  /// default), or without it, stepping in file order before components[position] (false).
  bool feedthrough = true;
  std::size_t position = 0;  ///< with feedthrough false: index in components it steps before
};

struct GraphSpec {
  std::string file;                    ///< the top-level graph file
  std::vector<std::string> files;      ///< every file read, top-level first
  std::string source_text;             ///< text of the top-level file, for recording metadata
  std::vector<std::string> overrides;  ///< --set lines applied, in order
  ClockSpec clock;
  std::vector<ComponentSpec> components;
  std::vector<ConnectionSpec> connections;
  std::vector<ExternalSpec> external;  ///< channels provided from outside when the graph runs
  /// Connections out of an external channel (from_component.from_port is its topic), in file
  /// order among themselves; the executor wires them to the channel's producer.
  std::vector<ConnectionSpec> external_connections;
  /// When not empty: the step order within a tick, by component or external producer name (the
  /// part of an external channel's topic before the dot), every one of them once. A process of a
  /// split graph takes the whole graph's order (framework/exec/partition.h), so that processes
  /// waiting on each other never wait in a circle. Empty: the executor's own order.
  std::vector<std::string> order;

  const ComponentSpec* component(const std::string& name) const;
  /// How topic "component.port" (an output or an external channel) travels between processes:
  /// the strongest delivery of the connections out of it (connections and
  /// external_connections), or `type`'s default when none leaves it here. Called on the whole
  /// graph, before partitioning, it gives every process of a split run the same answer.
  Delivery delivery_of(const std::string& topic, const MsgType& type) const;
};

}  // namespace cohort
