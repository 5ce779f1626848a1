// What the loop thread tells the server thread about a running graph for the live graph channel:
// a snapshot of the counts, taken on the loop thread when the server asks for one (about every
// half second) or the run control needs attention, so that reading the loop's counters needs no
// atomics on the loop's side and costs it one relaxed load per tick otherwise.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "framework/live/topic_counts.h"

namespace cohort::live {

/// One component's progress.
struct ComponentProgress {
  std::uint64_t steps = 0;                                      ///< steps so far
  std::vector<std::pair<std::string, std::uint64_t>> warnings;  ///< what it counted (ctx.warn), how often
};

struct RunSnapshot {
  bool taken = false;         ///< false until the loop took one
  std::int64_t time_ns = 0;   ///< simulated time of the latest tick run [ns]
  std::int64_t start_ns = 0;  ///< simulated time the run (or the counts, after a rewind) started from [ns]
  std::vector<TopicCounts::Summary> topics;   ///< by topic index
  std::vector<ComponentProgress> components;  ///< in the graph's component order
  /// Samples dropped downstream of the loop by others than the live feed (the recorder's queue,
  /// DDS), by topic index.
  std::vector<std::uint64_t> dropped;
};

class SnapshotExchange {
 public:
  /// Server thread: the next gate takes a snapshot.
  void request() { requested_.store(true, std::memory_order_relaxed); }
  /// Loop thread: one was asked for.
  bool requested() const { return requested_.load(std::memory_order_relaxed); }
  /// Loop thread: hands over `s` (swapped with the one held; `s` gets the previous one back, so
  /// its vectors are reused).
  void publish(RunSnapshot& s);
  /// Server thread: the latest snapshot.
  RunSnapshot latest() const;

 private:
  std::atomic<bool> requested_{true};
  mutable std::mutex mutex_;
  RunSnapshot held_;
};

}  // namespace cohort::live
