#include "framework/exec/tick_order.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "framework/core/schedule.h"

namespace cohort {

namespace {

std::string producer_of(const std::string& topic) {
  return topic.substr(0, topic.find('.'));
}

/// Components and external producers in file order (see tick_order).
std::vector<std::string> file_order(const GraphSpec& spec) {
  std::vector<std::string> ft_producers;
  std::map<std::size_t, std::vector<std::string>> before;  // position -> producers without feedthrough
  for (const ExternalSpec& x : spec.external) {
    const std::string p = producer_of(x.topic);
    auto& list = x.feedthrough ? ft_producers : before[std::min(x.position, spec.components.size())];
    if (std::find(list.begin(), list.end(), p) == list.end()) list.push_back(p);
  }
  std::vector<std::string> names;
  for (std::size_t i = 0; i <= spec.components.size(); ++i) {
    for (const std::string& p : before[i]) names.push_back(p);
    if (i < spec.components.size()) names.push_back(spec.components[i].name);
  }
  names.insert(names.end(), ft_producers.begin(), ft_producers.end());
  return names;
}

std::vector<std::string> checked_given_order(const GraphSpec& spec) {
  std::vector<std::string> names = file_order(spec), given = spec.order;
  std::sort(names.begin(), names.end());
  std::sort(given.begin(), given.end());
  const auto twice = std::adjacent_find(given.begin(), given.end());
  if (twice != given.end()) throw std::invalid_argument("the step order names '" + *twice + "' twice");
  if (names != given) {
    std::vector<std::string> odd;
    std::set_symmetric_difference(names.begin(), names.end(), given.begin(), given.end(),
                                  std::back_inserter(odd));
    throw std::invalid_argument("the step order and the graph differ in '" + odd.front() + "'");
  }
  return spec.order;
}

}  // namespace

std::vector<std::string> tick_order(const GraphSpec& spec,
                                    const std::function<bool(const std::string&)>& feedthrough) {
  const std::vector<std::string> names = spec.order.empty() ? file_order(spec) : checked_given_order(spec);
  std::map<std::string, int> rank;
  for (std::size_t i = 0; i < names.size(); ++i) rank[names[i]] = static_cast<int>(i);
  std::vector<bool> ft;
  for (const std::string& n : names) ft.push_back(feedthrough(n));
  std::vector<std::pair<int, int>> edges;
  auto edge = [&](const ConnectionSpec& c) {
    const auto from = rank.find(c.from_component), to = rank.find(c.to_component);
    if (from == rank.end() || to == rank.end())
      throw std::invalid_argument("connection " + c.from_component + "." + c.from_port + " -> " +
                                  c.to_component + "." + c.to_port +
                                  " names a component the graph does not have");
    edges.emplace_back(from->second, to->second);
  };
  for (const auto& c : spec.connections) edge(c);
  for (const auto& c : spec.external_connections) edge(c);
  const ScheduleResult r = schedule(ft, edges);
  if (!r.loop.empty()) throw std::invalid_argument("the graph has an algebraic loop");
  std::vector<std::string> order;
  for (int i : r.order) order.push_back(names[i]);
  if (!spec.order.empty() && order != spec.order)
    throw std::invalid_argument(
        "the given step order does not run the components without direct feedthrough first and the "
        "others after their producers");
  return order;
}

std::uint64_t period_ticks(double rate_hz, std::int64_t step_ns) {
  const double rate = rate_hz > 0 ? rate_hz : 1e9 / static_cast<double>(step_ns);
  const double ticks = 1e9 / rate / static_cast<double>(step_ns);
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(ticks)));
}

}  // namespace cohort
