// What the live graph channel (/cohort/graph) says about a graph that does not change while it
// runs: its components with their types, rates, every parameter (defaults filled in), ports and
// topics; its connections; and the topics served with their types. Built once before the run,
// from the graph as loaded and the registry (or, for a dry replay, the recording's graph).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "framework/core/graph_spec.h"
#include "framework/core/registry.h"
#include "framework/live/live_feed.h"

namespace cohort::live {

struct PortInfo {
  std::string name;
  std::string type;   ///< the message's IDL name
  std::string topic;  ///< outputs: "component.port"; inputs: ""
};

struct ComponentInfo {
  std::string name, type, process;  ///< process: "" when untagged
  double rate_hz = 0;               ///< [Hz]
  std::int64_t period_ns = 0;       ///< its step period on the graph's clock [ns]
  bool feedthrough = true;
  std::string params_json;  ///< a JSON object: every parameter, defaults filled in
  std::vector<PortInfo> inputs, outputs;
};

struct TopicInfo {
  std::string name, type;
  std::int64_t period_ns = 0;  ///< its producer's step period [ns]; 0 when unknown (outside the graph)
};

struct GraphInfo {
  std::string graph_file;
  std::vector<ComponentInfo> components;
  std::vector<std::pair<std::string, std::string>> connections;  ///< from, to ("component.port")
  std::vector<TopicInfo> topics;                                 ///< by topic index
};

/// The components and connections of `spec` (loaded and validated against `registry`); a
/// connection out of an external channel has the channel's topic as `from`.
GraphInfo describe_graph(const GraphSpec& spec, const Registry& registry);

/// Fills info.topics from what the feed serves (by topic index), each with its producer's
/// period when the producer is a component of info.
void describe_topics(GraphInfo& info, const std::vector<FeedTopic>& topics);

/// A JSON number: the shortest text that reads back the same; non-finite numbers as null.
void append_number(std::string& out, double v);

/// A parameter value as JSON (numbers as the shortest text that reads back the same, non-finite
/// numbers as null).
void append_param_json(std::string& out, const ParamValue& v);

}  // namespace cohort::live
