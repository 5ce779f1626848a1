#include "framework/live/graph_json.h"

#include <algorithm>

#include "framework/live/json_writer.h"

namespace cohort::live {
namespace {

void ports(JsonWriter& w, const std::vector<PortInfo>& ports, bool with_topic) {
  w.begin_array();
  for (const PortInfo& p : ports) {
    w.begin_object().key("name").string(p.name).key("type").string(p.type);
    if (with_topic) w.key("topic").string(p.topic);
    w.end_object();
  }
  w.end_array();
}

void component(JsonWriter& w, const ComponentInfo& c, const ComponentProgress* p) {
  w.begin_object().key("name").string(c.name).key("type").string(c.type).key("process").string(c.process);
  w.key("rate_hz")
      .number(c.rate_hz)
      .key("feedthrough")
      .boolean(c.feedthrough)
      .key("params")
      .raw(c.params_json);
  ports(w.key("inputs"), c.inputs, false);
  ports(w.key("outputs"), c.outputs, true);
  w.key("steps").unsigned_integer(p ? p->steps : 0).key("warnings").begin_array();
  if (p)
    for (const auto& [text, count] : p->warnings)
      w.begin_object().key("text").string(text).key("count").unsigned_integer(count).end_object();
  w.end_array().end_object();
}

void topics(JsonWriter& w, const GraphMessageParts& m) {
  const RunSnapshot& s = *m.snapshot;
  const std::int64_t now = s.taken ? s.time_ns : m.state.time_ns;
  w.begin_array();
  for (std::size_t k = 0; k < m.graph->topics.size(); ++k) {
    const TopicInfo& t = m.graph->topics[k];
    if (t.name.empty()) continue;
    const TopicCounts::Summary c = k < s.topics.size() ? s.topics[k] : TopicCounts::Summary{};
    std::uint64_t dropped = c.dropped;
    if (k < s.dropped.size()) dropped += s.dropped[k];
    if (m.client_dropped && k < m.client_dropped->size()) dropped += (*m.client_dropped)[k];
    w.begin_object().key("topic").string(t.name).key("type").string(t.type);
    w.key("count")
        .unsigned_integer(c.count)
        .key("rate_hz")
        .number(c.rate_hz())
        .key("last_ns")
        .integer(c.last_ns);
    w.key("stale").boolean(stale(c.last_ns, c.count, now, t.period_ns, s.start_ns));
    w.key("dropped").unsigned_integer(dropped).end_object();
  }
  w.end_array();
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
  std::string out;
  JsonWriter w(out);
  w.begin_object().key("time_ns").integer(s.taken ? s.time_ns : m.state.time_ns);
  w.key("paused")
      .boolean(m.state.paused)
      .key("rate")
      .number(m.state.rate)
      .key("graph_file")
      .string(g.graph_file);
  w.key("components").begin_array();
  for (std::size_t i = 0; i < g.components.size(); ++i)
    component(w, g.components[i], i < s.components.size() ? &s.components[i] : nullptr);
  w.end_array().key("connections").begin_array();
  for (const auto& [from, to] : g.connections)
    w.begin_object().key("from").string(from).key("to").string(to).end_object();
  w.end_array();
  topics(w.key("topics"), m);
  w.key("replay");
  if (m.replay)
    w.begin_object()
        .key("start_ns")
        .integer(m.replay->first)
        .key("end_ns")
        .integer(m.replay->second)
        .end_object();
  else
    w.null();
  w.end_object();
  return out;
}

}  // namespace cohort::live
