#include "framework/live/executor_feed.h"

#include <algorithm>

#include "framework/live/graph_info.h"
#include "framework/live/live_server.h"

namespace cohort::live {

void serve_executor(LiveSession& s, Executor& ex, const Registry& registry,
                    const std::vector<std::string>& unfed) {
  ex.subscribe(s.feed(), [](const Topic&) { return true; });
  for (const Topic& t : ex.external_topics())
    if (std::find(unfed.begin(), unfed.end(), t.name) == unfed.end()) ex.subscribe(t.index, s.feed());
  s.describe(describe_graph(ex.spec(), registry), topic_edges(ex.spec(), s.feed().topics()));
  s.on_progress([&ex](std::int64_t, std::vector<ComponentProgress>& out) {
    out.resize(ex.size());
    for (std::size_t i = 0; i < ex.size(); ++i) {
      out[i].steps = ex.stats(i).steps;
      const auto& w = ex.context(i).warnings();
      out[i].warnings.resize(w.size());
      for (std::size_t j = 0; j < w.size(); ++j) out[i].warnings[j] = {w[j].what, w[j].count};
    }
  });
}

std::function<GateAction(double& rate)> session_gate(LiveSession& s, const Executor& ex) {
  return [&s, &ex](double& rate) { return s.gate(ex.now_ns(), rate); };
}

}  // namespace cohort::live
