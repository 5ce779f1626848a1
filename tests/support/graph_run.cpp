#include "tests/support/graph_run.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "components/all_components.h"
#include "framework/graph/loader.h"

namespace cohort::testing {

const Registry& all_components() {
  return built_in_components();
}

std::optional<GraphSpec> load_test_graph(const std::string& graph, const std::vector<std::string>& overrides,
                                         std::optional<std::uint64_t> seed) {
  LoadOptions opts;
  opts.overrides = overrides;
  opts.seed = seed;
  Diagnostics diag;
  const std::string path = std::string(COHORT_SOURCE_DIR) + "/" + graph;
  auto g = load_graph(path, all_components(), opts, diag);
  if (!g) {
    std::string all;
    for (const auto& e : diag.items()) all += e.str() + "\n";
    ADD_FAILURE() << "cannot load " << path << ":\n" << all;
  }
  return g;
}

void ContactLog::add(const msgs::CollisionLog& log) {
  const std::size_t fresh = log.total - total_;
  for (std::size_t k = log.recent.size() - std::min<std::size_t>(fresh, log.recent.size());
       k < log.recent.size(); ++k)
    contacts_.push_back({log.recent[k].time, log.recent[k].a, log.recent[k].b});
  total_ = log.total;
}

}  // namespace cohort::testing
