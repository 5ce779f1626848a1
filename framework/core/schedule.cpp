#include "framework/core/schedule.h"

#include <functional>
#include <queue>

namespace cohort {

ScheduleResult schedule(const std::vector<bool>& feedthrough, const std::vector<std::pair<int, int>>& edges) {
  const int n = static_cast<int>(feedthrough.size());
  std::vector<std::vector<int>> out(n);
  std::vector<int> indegree(n, 0);
  for (auto [a, b] : edges) {
    // Only edges between feedthrough components constrain the order: a component without
    // feedthrough steps first anyway, and what it reads was published in an earlier tick.
    if (a == b && feedthrough[a]) {
      return {{}, {a, a}};
    }
    if (!feedthrough[a] || !feedthrough[b] || a == b) continue;
    out[a].push_back(b);
    ++indegree[b];
  }
  ScheduleResult r;
  for (int i = 0; i < n; ++i)
    if (!feedthrough[i]) r.order.push_back(i);
  std::priority_queue<int, std::vector<int>, std::greater<int>> ready;
  for (int i = 0; i < n; ++i)
    if (feedthrough[i] && indegree[i] == 0) ready.push(i);
  while (!ready.empty()) {
    const int i = ready.top();
    ready.pop();
    r.order.push_back(i);
    for (int j : out[i])
      if (--indegree[j] == 0) ready.push(j);
  }
  if (static_cast<int>(r.order.size()) == n) return r;

  // Some feedthrough components never became ready: walk backwards along unresolved edges from
  // one of them until a node repeats; that closed walk is a loop.
  std::vector<std::vector<int>> in(n);
  for (auto [a, b] : edges)
    if (feedthrough[a] && feedthrough[b] && indegree[b] > 0 && indegree[a] > 0) in[b].push_back(a);
  int start = -1;
  for (int i = 0; i < n && start < 0; ++i)
    if (feedthrough[i] && indegree[i] > 0) start = i;
  std::vector<int> pos(n, -1), walk;
  int v = start;
  while (pos[v] < 0) {
    pos[v] = static_cast<int>(walk.size());
    walk.push_back(v);
    v = in[v].front();
  }
  std::vector<int> loop(walk.begin() + pos[v], walk.end());
  loop.push_back(v);
  // The walk went against the edges; report it in the direction data flows.
  r.loop.assign(loop.rbegin(), loop.rend());
  r.order.clear();
  return r;
}

}  // namespace cohort
