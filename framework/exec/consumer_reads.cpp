#include "framework/exec/consumer_reads.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "framework/exec/tick_order.h"

namespace cohort {

bool TopicReads::needed(std::uint64_t s, std::uint64_t next) const {
  for (const Read& r : reads) {
    const std::uint64_t q = r.period_ticks;
    // The consumer's first read that sees s: at s or after it (this_tick), or after it.
    const std::uint64_t first = r.this_tick ? (s + q - 1) / q * q : (s / q + 1) * q;
    if (r.this_tick ? first < next : first <= next) return true;
  }
  return false;
}

std::vector<TopicReads> consumer_reads(const GraphSpec& whole, const Registry& registry,
                                       const std::vector<CrossTopic>& topics) {
  const std::vector<std::string> order = tick_order(whole, [&](const std::string& name) {
    if (const ComponentSpec* c = whole.component(name)) return registry.schema(c->type).feedthrough;
    for (const ExternalSpec& x : whole.external)
      if (x.topic.substr(0, x.topic.find('.')) == name) return x.feedthrough;
    throw std::invalid_argument("no component or external channel '" + name + "'");
  });
  std::map<std::string, std::size_t> place;
  for (std::size_t i = 0; i < order.size(); ++i) place[order[i]] = i;
  std::vector<TopicReads> out;
  for (const CrossTopic& t : topics) {
    TopicReads tr;
    tr.producer_period_ticks = t.period_ticks;
    const ComponentSpec& producer = *whole.component(t.producer);
    std::vector<std::string> seen;
    for (const ConnectionSpec& c : whole.connections) {
      if (c.from_component + "." + c.from_port != t.topic) continue;
      const ComponentSpec& to = *whole.component(c.to_component);
      if (to.process == producer.process) continue;
      if (std::find(seen.begin(), seen.end(), to.name) != seen.end()) continue;
      seen.push_back(to.name);
      tr.reads.push_back(
          {period_ticks(to.rate_hz, whole.clock.step_ns), place.at(t.producer) < place.at(to.name)});
    }
    out.push_back(tr);
  }
  return out;
}

}  // namespace cohort
