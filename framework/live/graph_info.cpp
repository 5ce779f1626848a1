#include "framework/live/graph_info.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "framework/core/serialize.h"

namespace cohort::live {
namespace {}  // namespace

void append_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buf[32];
  for (int digits = 15; digits <= 17; ++digits) {  // the shortest that reads back the same
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  out += buf;
}

namespace {

void append_reals(std::string& out, const std::vector<double>& v) {
  out += '[';
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += ',';
    append_number(out, v[i]);
  }
  out += ']';
}

std::string params_json(const ComponentSchema& schema, const ParamValues& set) {
  std::string out = "{";
  for (const ParamSpec& p : schema.params) {
    const auto it = set.find(p.name);
    const ParamValue* v = it != set.end() ? &it->second : p.def ? &*p.def : nullptr;
    if (!v) continue;  // required and not set: the loader refused the graph already
    if (out.size() > 1) out += ',';
    append_json_string(out, p.name);
    out += ':';
    append_param_json(out, *v);
  }
  return out + "}";
}

std::int64_t period_of(double rate_hz, std::int64_t step_ns) {
  // As the executor rounds it: a whole number of clock steps, at least one.
  const double r = rate_hz > 0 ? rate_hz : 1e9 / static_cast<double>(step_ns);
  const auto ticks = std::max<long long>(1, std::llround(1e9 / r / static_cast<double>(step_ns)));
  return ticks * step_ns;
}

ComponentInfo describe_component(const ComponentSpec& c, const ComponentSchema& s, std::int64_t step_ns) {
  ComponentInfo info;
  info.name = c.name;
  info.type = c.type;
  info.process = c.process;
  info.period_ns = period_of(c.rate_hz, step_ns);
  info.rate_hz = c.rate_hz > 0 ? c.rate_hz : 1e9 / static_cast<double>(info.period_ns);
  info.feedthrough = s.feedthrough;
  info.params_json = params_json(s, c.params);
  for (const PortSpec& p : s.inputs) info.inputs.push_back({p.name, p.type->name, ""});
  for (const PortSpec& p : s.outputs) info.outputs.push_back({p.name, p.type->name, c.name + "." + p.name});
  return info;
}

}  // namespace

void append_param_json(std::string& out, const ParamValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return append_number(out, *d);
  if (const auto* i = std::get_if<std::int64_t>(&v)) {
    out += std::to_string(*i);
    return;
  }
  if (const auto* b = std::get_if<bool>(&v)) {
    out += *b ? "true" : "false";
    return;
  }
  if (const auto* s = std::get_if<std::string>(&v)) return append_json_string(out, *s);
  if (const auto* r = std::get_if<std::vector<double>>(&v)) return append_reals(out, *r);
  const Table& t = std::get<Table>(v);
  out += '[';
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i) out += ',';
    append_reals(out, t[i]);
  }
  out += ']';
}

GraphInfo describe_graph(const GraphSpec& spec, const Registry& registry) {
  GraphInfo g;
  g.graph_file = spec.file;
  for (const ComponentSpec& c : spec.components)
    if (registry.has(c.type))
      g.components.push_back(describe_component(c, registry.schema(c.type), spec.clock.step_ns));
  for (const ConnectionSpec& c : spec.connections)
    g.connections.emplace_back(c.from_component + "." + c.from_port, c.to_component + "." + c.to_port);
  for (const ConnectionSpec& c : spec.external_connections)
    g.connections.emplace_back(c.from_component + "." + c.from_port, c.to_component + "." + c.to_port);
  return g;
}

void describe_topics(GraphInfo& info, const std::vector<FeedTopic>& topics) {
  std::map<std::string, std::int64_t> period;
  for (const ComponentInfo& c : info.components) period[c.name] = c.period_ns;
  info.topics.clear();
  for (const FeedTopic& t : topics) {
    TopicInfo ti{t.name, t.schema_name, 0};
    const auto it = period.find(t.name.substr(0, t.name.find('.')));
    // A producer outside the graph (an external channel) has the name of no component.
    if (!t.name.empty() && it != period.end()) ti.period_ns = it->second;
    info.topics.push_back(std::move(ti));
  }
}

}  // namespace cohort::live
