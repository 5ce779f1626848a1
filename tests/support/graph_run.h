// Running a graph file in process from tests: the registry of every built component type, loading
// with the test failing on any diagnostic, and the plant's contacts as the tests judge them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "components/metrics/formation_metrics.h"
#include "components/msgs/world.h"
#include "framework/core/graph_spec.h"
#include "framework/core/registry.h"

namespace cohort::testing {

/// Every component type of this build (register_all_components), built once.
const Registry& all_components();

/// Loads `graph` (a path relative to the repository top) with "component.param=value" overrides
/// and, if given, a seed replacing clock.seed. When it does not load, fails the current test with
/// every diagnostic and returns nullopt.
std::optional<GraphSpec> load_test_graph(const std::string& graph, const std::vector<std::string>& overrides,
                                         std::optional<std::uint64_t> seed);

/// Keeps every contact the plant reports: a CollisionLog carries the running total and only the
/// most recent contacts, so each publish adds those begun since the previous one.
class ContactLog {
 public:
  /// Takes one published log.
  void add(const msgs::CollisionLog& log);
  const std::vector<metrics::Contact>& contacts() const { return contacts_; }
  /// The plant's total at the last log (it can exceed contacts() if more began in one step than a
  /// log holds).
  std::uint32_t total() const { return total_; }

 private:
  std::vector<metrics::Contact> contacts_;
  std::uint32_t total_ = 0;
};

}  // namespace cohort::testing
