#include "framework/live/graph_json.h"

#include <algorithm>

#include "framework/core/serialize.h"

namespace cohort::live {
namespace {

void append_field(std::string& out, const char* name) {
  if (out.back() != '{') out += ',';
  out += '"';
  out += name;
  out += "\":";
}

void append_ports(std::string& out, const std::vector<PortInfo>& ports, bool with_topic) {
  out += '[';
  for (std::size_t i = 0; i < ports.size(); ++i) {
    if (i) out += ',';
    out += "{\"name\":";
    append_json_string(out, ports[i].name);
    out += ",\"type\":";
    append_json_string(out, ports[i].type);
    if (with_topic) {
      out += ",\"topic\":";
      append_json_string(out, ports[i].topic);
    }
    out += '}';
  }
  out += ']';
}

void append_component(std::string& out, const ComponentInfo& c, const ComponentProgress* p) {
  out += "{\"name\":";
  append_json_string(out, c.name);
  out += ",\"type\":";
  append_json_string(out, c.type);
  out += ",\"process\":";
  append_json_string(out, c.process);
  out += ",\"rate_hz\":";
  append_number(out, c.rate_hz);
  out += c.feedthrough ? ",\"feedthrough\":true" : ",\"feedthrough\":false";
  out += ",\"params\":" + c.params_json + ",\"inputs\":";
  append_ports(out, c.inputs, false);
  out += ",\"outputs\":";
  append_ports(out, c.outputs, true);
  out += ",\"steps\":" + std::to_string(p ? p->steps : 0) + ",\"warnings\":[";
  if (p)
    for (std::size_t i = 0; i < p->warnings.size(); ++i) {
      out += i ? ",{\"text\":" : "{\"text\":";
      append_json_string(out, p->warnings[i].first);
      out += ",\"count\":" + std::to_string(p->warnings[i].second) + "}";
    }
  out += "]}";
}

void append_topics(std::string& out, const GraphMessageParts& m) {
  const RunSnapshot& s = *m.snapshot;
  const std::int64_t now = s.taken ? s.time_ns : m.state.time_ns;
  out += '[';
  bool first = true;
  for (std::size_t k = 0; k < m.graph->topics.size(); ++k) {
    const TopicInfo& t = m.graph->topics[k];
    if (t.name.empty()) continue;
    const TopicCounts::Summary c = k < s.topics.size() ? s.topics[k] : TopicCounts::Summary{};
    std::uint64_t dropped = c.dropped;
    if (k < s.dropped.size()) dropped += s.dropped[k];
    if (m.client_dropped && k < m.client_dropped->size()) dropped += (*m.client_dropped)[k];
    out += first ? "{\"topic\":" : ",{\"topic\":";
    first = false;
    append_json_string(out, t.name);
    out += ",\"type\":";
    append_json_string(out, t.type);
    out += ",\"count\":" + std::to_string(c.count) + ",\"rate_hz\":";
    append_number(out, c.rate_hz());
    out += ",\"last_ns\":" + std::to_string(c.last_ns);
    out += stale(c.last_ns, c.count, now, t.period_ns, s.start_ns) ? ",\"stale\":true" : ",\"stale\":false";
    out += ",\"dropped\":" + std::to_string(dropped) + "}";
  }
  out += ']';
}

}  // namespace

bool stale(std::int64_t last_ns, std::uint64_t count, std::int64_t now_ns, std::int64_t period_ns,
           std::int64_t start_ns) {
  if (period_ns <= 0) return false;
  std::int64_t interval = period_ns;
  if (last_ns >= 0 && count > 0)
    interval = std::max(interval, (last_ns - start_ns) / static_cast<std::int64_t>(count));
  const std::int64_t since = last_ns >= 0 ? last_ns : start_ns;
  return now_ns - since >= kStalePeriods * interval;
}

std::string graph_message_json(const GraphMessageParts& m) {
  const GraphInfo& g = *m.graph;
  const RunSnapshot& s = *m.snapshot;
  std::string out = "{";
  append_field(out, "time_ns");
  out += std::to_string(s.taken ? s.time_ns : m.state.time_ns);
  append_field(out, "paused");
  out += m.state.paused ? "true" : "false";
  append_field(out, "rate");
  append_number(out, m.state.rate);
  append_field(out, "graph_file");
  append_json_string(out, g.graph_file);
  append_field(out, "components");
  out += '[';
  for (std::size_t i = 0; i < g.components.size(); ++i) {
    if (i) out += ',';
    append_component(out, g.components[i], i < s.components.size() ? &s.components[i] : nullptr);
  }
  out += ']';
  append_field(out, "connections");
  out += '[';
  for (std::size_t i = 0; i < g.connections.size(); ++i) {
    out += i ? ",{\"from\":" : "{\"from\":";
    append_json_string(out, g.connections[i].first);
    out += ",\"to\":";
    append_json_string(out, g.connections[i].second);
    out += '}';
  }
  out += ']';
  append_field(out, "topics");
  append_topics(out, m);
  append_field(out, "replay");
  if (m.replay)
    out += "{\"start_ns\":" + std::to_string(m.replay->first) +
           ",\"end_ns\":" + std::to_string(m.replay->second) + "}";
  else
    out += "null";
  return out + "}";
}

}  // namespace cohort::live
