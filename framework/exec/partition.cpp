#include "framework/exec/partition.h"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

#include "framework/exec/tick_order.h"

namespace cohort {

namespace {

const PortSpec* output_of(const Registry& reg, const ComponentSpec& c, const std::string& port) {
  for (const PortSpec& p : reg.schema(c.type).outputs)
    if (p.name == port) return &p;
  throw std::invalid_argument("component '" + c.name + "' has no output '" + port + "'");
}

std::vector<std::string> whole_order(const GraphSpec& whole, const Registry& reg) {
  return tick_order(whole, [&](const std::string& name) {
    if (const ComponentSpec* c = whole.component(name)) return reg.schema(c->type).feedthrough;
    for (const ExternalSpec& x : whole.external)
      if (x.topic.substr(0, x.topic.find('.')) == name) return x.feedthrough;
    throw std::invalid_argument("no component or external channel '" + name + "'");
  });
}

/// Where in the whole graph's file order a producer stands: the index among `kept` components
/// it steps before (ExternalSpec::position).
std::size_t position_among(const GraphSpec& whole, const std::string& producer, const std::string& process) {
  std::size_t kept = 0;
  for (const ComponentSpec& c : whole.components) {
    if (c.name == producer) return kept;
    if (c.process == process) ++kept;
  }
  return kept;
}

}  // namespace

std::vector<std::string> process_names(const GraphSpec& whole) {
  std::vector<std::string> names;
  for (const ComponentSpec& c : whole.components)
    if (std::find(names.begin(), names.end(), c.process) == names.end()) names.push_back(c.process);
  return names;
}

std::vector<CrossTopic> cross_topics(const GraphSpec& whole, const Registry& reg) {
  const std::vector<std::string> procs = process_names(whole);
  std::vector<CrossTopic> out;
  std::map<std::string, std::size_t> index;
  for (const ConnectionSpec& c : whole.connections) {
    const ComponentSpec& from = *whole.component(c.from_component);
    const ComponentSpec& to = *whole.component(c.to_component);
    if (from.process == to.process) continue;
    const std::string topic = c.from_component + "." + c.from_port;
    auto [it, fresh] = index.emplace(topic, out.size());
    if (fresh) {
      CrossTopic t;
      t.topic = topic;
      t.producer = from.name;
      t.process = from.process;
      t.type = output_of(reg, from, c.from_port)->type;
      t.period_ticks = period_ticks(from.rate_hz, whole.clock.step_ns);
      out.push_back(t);
    }
    auto& consumers = out[it->second].consumers;
    if (std::find(consumers.begin(), consumers.end(), to.process) == consumers.end())
      consumers.push_back(to.process);
  }
  for (CrossTopic& t : out)
    std::sort(t.consumers.begin(), t.consumers.end(), [&](const std::string& a, const std::string& b) {
      return std::find(procs.begin(), procs.end(), a) < std::find(procs.begin(), procs.end(), b);
    });
  return out;
}

GraphSpec partition(const GraphSpec& whole, const std::string& process, const Registry& reg) {
  const std::vector<std::string> procs = process_names(whole);
  if (std::find(procs.begin(), procs.end(), process) == procs.end())
    throw std::invalid_argument("the graph has no process '" + process + "'");
  GraphSpec part = whole;
  part.components.clear();
  part.connections.clear();
  part.external_connections.clear();
  part.external.clear();
  part.order.clear();
  for (const ComponentSpec& c : whole.components)
    if (c.process == process) part.components.push_back(c);
  std::set<std::string> kept_producers;  // components and external producers this process steps
  for (const ComponentSpec& c : part.components) kept_producers.insert(c.name);
  std::set<std::string> listed;
  for (const ConnectionSpec& c : whole.connections) {
    const ComponentSpec& to = *whole.component(c.to_component);
    if (to.process != process) continue;
    part.connections.push_back(c);  // in the whole graph's order, local or not
    const ComponentSpec& from = *whole.component(c.from_component);
    if (from.process == process) continue;
    const std::string topic = c.from_component + "." + c.from_port;
    if (!listed.insert(topic).second) continue;
    ExternalSpec x;
    x.topic = topic;
    x.type = output_of(reg, from, c.from_port)->type;
    x.loc = c.loc;
    x.feedthrough = reg.schema(from.type).feedthrough;
    x.position = position_among(whole, from.name, process);
    part.external.push_back(x);
    kept_producers.insert(from.name);
  }
  // The whole graph's own external channels that this process's components read.
  for (const ConnectionSpec& c : whole.external_connections)
    if (whole.component(c.to_component)->process == process) {
      part.external_connections.push_back(c);
      kept_producers.insert(c.from_component);
    }
  for (const ExternalSpec& x : whole.external)
    if (kept_producers.count(x.topic.substr(0, x.topic.find('.')))) part.external.push_back(x);
  for (const std::string& name : whole_order(whole, reg))
    if (kept_producers.count(name)) part.order.push_back(name);
  return part;
}

}  // namespace cohort
