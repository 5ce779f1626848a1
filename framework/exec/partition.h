// One graph file, several processes: the part of a whole graph that one process runs, and the
// connections between processes (which a transport such as DDS carries).
//
// A process runs its own components (ComponentSpec::process) and reads every output of another
// process that they read as an external channel. Each such channel's producer keeps the place
// it has in the whole graph's tick (GraphSpec::order is the whole graph's order restricted to
// the process), and every connection stays in the whole graph's order, so a fan-in input sees
// its producers in the same order as in one process. Together these make a split run compute
// what the whole graph computes, provided each external channel is given the samples its
// producer published (framework/exec/lockstep.h does that tick by tick).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "framework/core/graph_spec.h"
#include "framework/core/registry.h"

namespace cohort {

/// The process names of a graph in order of first appearance among its components; "" stands
/// for the untagged components when there are any.
std::vector<std::string> process_names(const GraphSpec& whole);

/// An output read by components of other processes than its producer's.
struct CrossTopic {
  std::string topic;                   ///< "component.port"
  std::string producer;                ///< the producing component
  std::string process;                 ///< the producer's process
  std::vector<std::string> consumers;  ///< processes that read it, in process_names order
  const MsgType* type = nullptr;
  std::uint64_t period_ticks = 1;  ///< ticks between two steps of the producer
};

/// Every output read across processes, in the order of the whole graph's connections.
std::vector<CrossTopic> cross_topics(const GraphSpec& whole, const Registry& registry);

/// The graph one process runs: its components, the connections into them (in the whole graph's
/// order), every output of another process they read as an external channel placed where its
/// producer steps, and the whole graph's step order restricted to these. The whole graph must
/// have passed validation. Throws std::invalid_argument for a process the graph does not name.
GraphSpec partition(const GraphSpec& whole, const std::string& process, const Registry& registry);

}  // namespace cohort
