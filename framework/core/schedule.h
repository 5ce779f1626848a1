// Order of components within a tick. Components without direct feedthrough step first, in the
// order given; the others follow in topological order of their connections, ties broken by the
// order given. A cycle among direct-feedthrough components (an algebraic loop) has no order.
#pragma once

#include <utility>
#include <vector>

namespace cohort {

struct ScheduleResult {
  std::vector<int> order;  ///< component indices in step order (empty when there is a loop)
  std::vector<int> loop;   ///< one algebraic loop, as a closed path of indices (first == last)
};

/// feedthrough[i]: component i's outputs depend on its inputs of the same step.
/// edges: (producer, consumer) pairs, one per connection.
ScheduleResult schedule(const std::vector<bool>& feedthrough, const std::vector<std::pair<int, int>>& edges);

}  // namespace cohort
